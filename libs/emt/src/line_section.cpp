#include "nmg/emt/line_section.hpp"

#include <numbers>
#include <utility>

#include "parameter_checks.hpp"

namespace nmg::emt {

template <int N>
LineParameters<N> LineParameters<N>::per_length(const Mat<N>& r_ohm_per_len, const Mat<N>& x_ohm_per_len,
                                                const Mat<N>& c_f_per_len, double length, double frequency_hz) {
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  return {length * r_ohm_per_len, (length / omega) * x_ohm_per_len, length * c_f_per_len};
}

template <int N>
LineSection<N>::LineSection(std::string name, Nodes<N> from, Nodes<N> to, const LineParameters<N>& p)
    : ComponentImpl<LineSection<N>>(std::move(name)), from_(from), to_(to), has_shunt_(!p.c_f.isZero(0.0)), p_(p) {
  detail::require(p.r_ohm.allFinite() && p.l_h.allFinite() && p.c_f.allFinite(), this->name(),
                  "line matrices must be finite");
  detail::require(p.l_h.diagonal().minCoeff() > 0.0, this->name(), "series inductance must be > 0 on every phase");
}

template <int N>
void LineSection<N>::prepare(const PrepareContext& ctx) {
  series_.configure_rl(p_.r_ohm, p_.l_h, ctx.step_s);
  shunt_from_.configure(0.5 * p_.c_f, ctx.step_s);
  shunt_to_.configure(0.5 * p_.c_f, ctx.step_s);
}

template <int N>
void LineSection<N>::stamp_matrix(MatrixStamper& m) const {
  stamp_branch_conductance<N>(m, from_, to_, series_.conductance_s());
  if (has_shunt_) {
    stamp_branch_conductance<N>(m, from_, ground_, shunt_from_.conductance_s());
    stamp_branch_conductance<N>(m, to_, ground_, shunt_to_.conductance_s());
  }
}

template <int N>
void LineSection<N>::stamp_history(RhsView rhs) const {
  // Series and shunt histories summed per terminal: one scatter per node, none to ground.
  const Vec<N>& ih = series_.history_a();
  for (std::size_t k = 0; k < N; ++k) {
    const int p = static_cast<int>(k);
    if (from_[k] != kGround) rhs[from_[k]] -= ih[p] + shunt_from_.history_a()[p];
    if (to_[k] != kGround) rhs[to_[k]] += ih[p] - shunt_to_.history_a()[p];
  }
}

template <int N>
void LineSection<N>::set_next_step_rule(IntegrationRule rule) {
  series_.set_history_rule(rule);
  shunt_from_.set_history_rule(rule);
  shunt_to_.set_history_rule(rule);
}

template <int N>
void LineSection<N>::update(SolutionView x) {
  const Vec<N> v_from = node_voltages<N>(x, from_);
  const Vec<N> v_to = node_voltages<N>(x, to_);
  series_.advance(v_from - v_to);
  if (has_shunt_) {
    shunt_from_.advance(v_from);
    shunt_to_.advance(v_to);
  }
}

template <int N>
void LineSection<N>::initialize_from_phasors(const PhasorView& v, double omega_rad_s) {
  series_.set_steady_state(v.branch_voltage<N>(from_, to_), omega_rad_s);
  shunt_from_.set_steady_state(v.branch_voltage<N>(from_, ground_), omega_rad_s);
  shunt_to_.set_steady_state(v.branch_voltage<N>(to_, ground_), omega_rad_s);
}

template <int N>
void LineSection<N>::reset_state() {
  series_.set_state(Vec<N>::Zero(), Vec<N>::Zero());
  shunt_from_.set_state(Vec<N>::Zero(), Vec<N>::Zero());
  shunt_to_.set_state(Vec<N>::Zero(), Vec<N>::Zero());
}

template <int N>
Vec<N> LineSection<N>::from_current_a() const {
  return series_.current_a() + shunt_from_.current_a();
}

template <int N>
Vec<N> LineSection<N>::to_current_a() const {
  return shunt_to_.current_a() - series_.current_a();
}

template struct LineParameters<1>;
template struct LineParameters<2>;
template struct LineParameters<3>;
template class LineSection<1>;
template class LineSection<2>;
template class LineSection<3>;

}  // namespace nmg::emt
