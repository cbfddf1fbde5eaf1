#include "nmg/emt/transformer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "parameter_checks.hpp"

namespace nmg::emt {

namespace {

double winding_voltage_v(const Winding& w, int phases) {
  const bool line_to_neutral = phases == 3 && w.connection == WindingConnection::wye;
  return line_to_neutral ? w.rated_v / std::sqrt(3.0) : w.rated_v;
}

NodeIndex second_terminal(const Winding& w, int phases, int leg) {
  if (phases == 1) return w.neutral;
  const auto p = static_cast<std::size_t>(leg);
  switch (w.connection) {
    case WindingConnection::wye: return w.neutral;
    case WindingConnection::delta_ab: return w.nodes[(p + 1) % 3];
    case WindingConnection::delta_ac: return w.nodes[(p + 2) % 3];
  }
  return kGround;
}

/// Index of the pair (i, j), i < j, in {x12} or {x12, x13, x23}.
int pair_index(int i, int j, int windings) {
  int index = 0;
  for (int a = 0; a < windings; ++a) {
    for (int b = a + 1; b < windings; ++b, ++index) {
      if (a == i && b == j) return index;
    }
  }
  return -1;
}

}  // namespace

template <int W>
Transformer<W>::Transformer(std::string name, const TransformerParameters<W>& p) : ComponentImpl<Transformer<W>>(std::move(name)), p_(p) {
  detail::require(p.phases == 1 || p.phases == 3, this->name(), "phases must be 1 or 3");
  detail::require_positive(p.rated_va, this->name(), "rated_va");
  detail::require_positive(p.frequency_hz, this->name(), "frequency_hz");
  for (double x : p.x_pu) detail::require_positive(x, this->name(), "x_pu");
  detail::require(p.x_magnetizing_pu >= 0.0 && p.r_core_pu >= 0.0, this->name(), "magnetizing data must be >= 0");
  for (int k = 0; k < W; ++k) {
    const Winding& w = p.windings[static_cast<std::size_t>(k)];
    detail::require_positive(w.rated_v, this->name(), "winding rated_v");
    detail::require_positive(w.tap, this->name(), "winding tap");
    detail::require(w.r_pu >= 0.0, this->name(), "winding r_pu must be >= 0");
    detail::require(p.phases == 3 || w.connection == WindingConnection::wye, this->name(),
                    "a single-phase winding is connected between nodes[0] and neutral");
    for (int leg = 0; leg < p.phases; ++leg) {
      const auto l = static_cast<std::size_t>(leg);
      from_[l][static_cast<std::size_t>(k)] = w.nodes[l];
      to_[l][static_cast<std::size_t>(k)] = second_terminal(w, p.phases, leg);
    }
  }
}

template <int W>
Mat<W> Transformer<W>::gamma_per_h() const {
  const double s_leg_va = p_.rated_va / p_.phases;
  const double v1 = winding_voltage_v(p_.windings[0], p_.phases);
  const double omega = 2.0 * std::numbers::pi * p_.frequency_hz;
  const double l_base_h = v1 * v1 / s_leg_va / omega;  // 1 pu of inductance on winding 1
  auto l_pair_h = [&](int i, int j) { return p_.x_pu[static_cast<std::size_t>(pair_index(i, j, W))] * l_base_h; };

  // Branch inductances between winding 1 and winding k (k = 2..W), all referred to
  // winding 1 at rated turns.
  Eigen::Matrix<double, W - 1, W - 1> l_b;
  for (int i = 1; i < W; ++i) {
    for (int j = 1; j < W; ++j) {
      l_b(i - 1, j - 1) = i == j ? l_pair_h(0, i) : 0.5 * (l_pair_h(0, i) + l_pair_h(0, j) - l_pair_h(std::min(i, j), std::max(i, j)));
    }
  }
  Eigen::Matrix<double, W - 1, W> a = Eigen::Matrix<double, W - 1, W>::Zero();
  a.col(0).setOnes();
  a.template rightCols<W - 1>() = -Eigen::Matrix<double, W - 1, W - 1>::Identity();
  Mat<W> gamma_referred = a.transpose() * l_b.inverse() * a;
  if (p_.x_magnetizing_pu > 0.0) gamma_referred(0, 0) += 1.0 / (p_.x_magnetizing_pu * l_base_h);

  Vec<W> turns;  // turns of each winding relative to winding 1 at rated turns
  for (int k = 0; k < W; ++k) {
    const Winding& w = p_.windings[static_cast<std::size_t>(k)];
    turns[k] = winding_voltage_v(w, p_.phases) * w.tap / v1;
  }
  return gamma_referred.cwiseQuotient(turns * turns.transpose());
}

template <int W>
void Transformer<W>::configure() {
  const double s_leg_va = p_.rated_va / p_.phases;
  for (int k = 0; k < W; ++k) {
    const Winding& w = p_.windings[static_cast<std::size_t>(k)];
    // At the winding's tap, as OpenDSS refers per-unit impedances (the leakage L below too).
    const double vk = winding_voltage_v(w, p_.phases) * w.tap;
    r_ohm_(k, k) = w.r_pu * vk * vk / s_leg_va;
  }
  const double v1 = winding_voltage_v(p_.windings[0], p_.phases);
  g_core_s_ = p_.r_core_pu > 0.0 ? s_leg_va / (p_.r_core_pu * v1 * v1) : 0.0;
  const Mat<W> gamma = gamma_per_h();
  for (int leg = 0; leg < legs(); ++leg) legs_[static_cast<std::size_t>(leg)].configure_gamma(r_ohm_, gamma, step_s_);
}

template <int W>
void Transformer<W>::prepare(const PrepareContext& ctx) {
  step_s_ = ctx.step_s;
  configure();
}

template <int W>
void Transformer<W>::set_tap(int winding, double tap) {
  detail::require(winding >= 0 && winding < W, this->name(), "winding index out of range");
  detail::require_positive(tap, this->name(), "tap");
  p_.windings[static_cast<std::size_t>(winding)].tap = tap;
  if (step_s_ > 0.0) configure();
  this->request_restamp(RestampCause::parameter_change);
}

template <int W>
void Transformer<W>::stamp_matrix(MatrixStamper& m) const {
  for (std::size_t leg = 0; leg < static_cast<std::size_t>(legs()); ++leg) {
    Mat<W> g = legs_[leg].conductance_s();
    g(0, 0) += g_core_s_;
    stamp_branch_conductance<W>(m, from_[leg], to_[leg], g);
  }
}

template <int W>
void Transformer<W>::stamp_history(RhsView rhs) const {
  for (std::size_t leg = 0; leg < static_cast<std::size_t>(legs()); ++leg) {
    inject_branch_current<W>(rhs, from_[leg], to_[leg], legs_[leg].history_a());
  }
}

template <int W>
void Transformer<W>::set_next_step_rule(IntegrationRule rule) {
  for (RlCompanion<W>& leg : legs_) leg.set_history_rule(rule);
}

template <int W>
void Transformer<W>::update(SolutionView x) {
  for (std::size_t leg = 0; leg < static_cast<std::size_t>(legs()); ++leg) {
    v_v_[leg] = branch_voltage<W>(x, from_[leg], to_[leg]);
    legs_[leg].advance(v_v_[leg]);
  }
}

template <int W>
void Transformer<W>::initialize_from_phasors(const PhasorView& v, double omega_rad_s) {
  for (std::size_t leg = 0; leg < static_cast<std::size_t>(legs()); ++leg) {
    const CVec<W> vb = v.branch_voltage<W>(from_[leg], to_[leg]);
    v_v_[leg] = vb.real();
    legs_[leg].set_steady_state(vb, omega_rad_s);
  }
}

template <int W>
void Transformer<W>::reset_state() {
  for (std::size_t leg = 0; leg < 3; ++leg) {
    v_v_[leg].setZero();
    legs_[leg].set_state(Vec<W>::Zero(), Vec<W>::Zero());
  }
}

template <int W>
Vec<W> Transformer<W>::winding_current_a(int leg) const {
  const auto l = static_cast<std::size_t>(leg);
  Vec<W> i = legs_[l].current_a();
  i[0] += g_core_s_ * v_v_[l][0];
  return i;
}

template class Transformer<2>;
template class Transformer<3>;

}  // namespace nmg::emt
