#include "nmg/emt/impedance_load.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "parameter_checks.hpp"

namespace nmg::emt {

PhaseImpedance PhaseImpedance::from_power(double p_w, double q_var, double v_rms, double frequency_hz) {
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  const double v2 = v_rms * v_rms;
  PhaseImpedance z;
  if (p_w != 0.0) z.r_ohm = v2 / p_w;
  if (q_var > 0.0) z.l_h = v2 / (omega * q_var);
  if (q_var < 0.0) z.c_f = -q_var / (omega * v2);
  return z;
}

template <int N>
ImpedanceLoad<N>::ImpedanceLoad(std::string name, const BranchTerminals<N>& terminals,
                                const std::array<PhaseImpedance, N>& phases)
    : ComponentImpl<ImpedanceLoad<N>>(std::move(name)), t_(terminals) {
  for (int k = 0; k < N; ++k) {
    const PhaseImpedance& z = phases[static_cast<std::size_t>(k)];
    detail::require(z.r_ohm > 0.0 && z.l_h > 0.0 && z.c_f >= 0.0 && std::isfinite(z.c_f), this->name(),
                    "R and L must be > 0 (infinite: absent), C >= 0 and finite");
    g_r_s_[k] = std::isinf(z.r_ohm) ? 0.0 : 1.0 / z.r_ohm;
    inverse_l_per_h_[k] = std::isinf(z.l_h) ? 0.0 : 1.0 / z.l_h;
    c_f_[k] = z.c_f;
  }
}

template <int N>
void ImpedanceLoad<N>::prepare(const PrepareContext& ctx) {
  g_l_s_ = (0.5 * ctx.step_s) * inverse_l_per_h_;
  g_c_s_ = (2.0 / ctx.step_s) * c_f_;
  refresh_history();
}

template <int N>
void ImpedanceLoad<N>::refresh_history() {
  set_next_step_rule(IntegrationRule::trapezoidal);
}

template <int N>
void ImpedanceLoad<N>::set_next_step_rule(IntegrationRule rule) {
  if (rule == IntegrationRule::trapezoidal) {
    ih_l_a_ = g_l_s_.cwiseProduct(v_v_) + i_l_a_;
    ih_c_a_ = -(g_c_s_.cwiseProduct(v_v_) + i_c_a_);
  } else {  // backward Euler at h/2, the same G_L and G_C
    ih_l_a_ = i_l_a_;
    ih_c_a_ = -g_c_s_.cwiseProduct(v_v_);
  }
  ih_a_ = ih_l_a_ + ih_c_a_;
}

template <int N>
void ImpedanceLoad<N>::stamp_matrix(MatrixStamper& m) const {
  const Vec<N> g = g_r_s_ + g_l_s_ + g_c_s_;
  for (std::size_t k = 0; k < N; ++k) {
    stamp_branch_conductance<1>(m, {t_.from[k]}, {t_.to[k]}, Mat<1>::Constant(g[static_cast<int>(k)]));
  }
}

template <int N>
void ImpedanceLoad<N>::stamp_history(RhsView rhs) const {
  inject_branch_current<N>(rhs, t_.from, t_.to, ih_a_);
}

template <int N>
void ImpedanceLoad<N>::update(SolutionView x) {
  // refresh_history() fused in, phase by phase: Eigen's element-wise products of 3-vectors
  // stay out-of-line calls at -O2, and loads are half the components of a feeder.
#pragma GCC unroll 4
  for (int k = 0; k < N; ++k) {
    const auto p = static_cast<std::size_t>(k);
    const double v = x[t_.from[p]] - x[t_.to[p]];
    const double gl_v = g_l_s_[k] * v, gc_v = g_c_s_[k] * v;
    const double i_l = gl_v + ih_l_a_[k], i_c = gc_v + ih_c_a_[k];
    v_v_[k] = v;
    i_l_a_[k] = i_l;
    i_c_a_[k] = i_c;
    i_a_[k] = g_r_s_[k] * v + i_l + i_c;
    ih_l_a_[k] = gl_v + i_l;
    ih_c_a_[k] = -(gc_v + i_c);
    ih_a_[k] = ih_l_a_[k] + ih_c_a_[k];
  }
}

template <int N>
void ImpedanceLoad<N>::initialize_from_phasors(const PhasorView& v, double omega_rad_s) {
  using C = std::complex<double>;
  const CVec<N> vb = v.branch_voltage<N>(t_.from, t_.to);
  v_v_ = vb.real();
  i_l_a_ = (vb.cwiseProduct(inverse_l_per_h_.template cast<C>()) / C(0.0, omega_rad_s)).real();
  i_c_a_ = (C(0.0, omega_rad_s) * vb.cwiseProduct(c_f_.template cast<C>())).real();
  i_a_ = g_r_s_.cwiseProduct(v_v_) + i_l_a_ + i_c_a_;
  refresh_history();
}

template <int N>
void ImpedanceLoad<N>::reset_state() {
  v_v_.setZero();
  i_a_.setZero();
  i_l_a_.setZero();
  i_c_a_.setZero();
  refresh_history();
}

template class ImpedanceLoad<1>;
template class ImpedanceLoad<2>;
template class ImpedanceLoad<3>;

}  // namespace nmg::emt
