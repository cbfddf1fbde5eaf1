#include "nmg/emt/controlled_source.hpp"

#include <cmath>
#include <numbers>
#include <utility>

#include "parameter_checks.hpp"

namespace nmg::emt {

template <int N>
ControlledSource<N>::ControlledSource(std::string name, SourceKind kind, Nodes<N> pos, Nodes<N> neg,
                                      double series_r_ohm)
    : ComponentImpl<ControlledSource<N>>(std::move(name)), kind_(kind), pos_(pos), neg_(neg), series_r_ohm_(series_r_ohm) {
  detail::require(std::isfinite(series_r_ohm) && series_r_ohm >= 0.0, this->name(), "series_r_ohm must be >= 0");
  detail::require(kind == SourceKind::voltage || series_r_ohm == 0.0, this->name(),
                  "a current source takes no series resistance");
}

template <int N>
void ControlledSource<N>::prepare(const PrepareContext& ctx) {
  for (int k = 0; k < N; ++k) current_unknowns_[static_cast<std::size_t>(k)] = ctx.first_extra_unknown + k;
}

template <int N>
void ControlledSource<N>::stamp_matrix(MatrixStamper& m) const {
  if (kind_ == SourceKind::current) return;
  // Unknown j_k: current out of pos_k into the network. KCL rows get -j at pos, +j at
  // neg; the source row reads v_pos - v_neg + r j = e (terminal voltage e - r j).
  for (std::size_t k = 0; k < N; ++k) {
    const UnknownIndex j = current_unknowns_[k];
    m.add(pos_[k], j, -1.0);
    m.add(neg_[k], j, 1.0);
    m.add(j, pos_[k], 1.0);
    m.add(j, neg_[k], -1.0);
    m.add(j, j, series_r_ohm_);
  }
}

template <int N>
void ControlledSource<N>::stamp_sources(RhsView rhs, double t_next_s) const {
  const Vec<N> value = value_at(t_next_s);
  for (std::size_t k = 0; k < N; ++k) {
    const double vk = value[static_cast<int>(k)];
    if (kind_ == SourceKind::voltage) {
      rhs[current_unknowns_[k]] += vk;
    } else {
      rhs[pos_[k]] += vk;
      rhs[neg_[k]] -= vk;
    }
  }
}

template <int N>
void ControlledSource<N>::update(SolutionView x) {
  v_v_ = branch_voltage<N>(x, pos_, neg_);
  if (kind_ == SourceKind::voltage) {
    for (std::size_t k = 0; k < N; ++k) i_a_[static_cast<int>(k)] = x[current_unknowns_[k]];
  } else {
    i_a_ = value_;
  }
}

template <int N>
SinusoidalVoltageSource<N>::SinusoidalVoltageSource(std::string name, Nodes<N> pos, Nodes<N> neg,
                                                    const CVec<N>& e_peak_v, double frequency_hz,
                                                    double series_r_ohm)
    : ControlledSource<N>(std::move(name), SourceKind::voltage, pos, neg, series_r_ohm),
      e_peak_v_(e_peak_v),
      omega_rad_s_(2.0 * std::numbers::pi * frequency_hz) {
  detail::require_positive(frequency_hz, this->name(), "frequency_hz");
}

template <int N>
Vec<N> SinusoidalVoltageSource<N>::value_at(double t_next_s) const {
  return (e_peak_v_ * std::polar(1.0, omega_rad_s_ * t_next_s)).real();
}

CVec<3> balanced_phasors(double v_ll_rms, double angle_a_rad) {
  const double peak = v_ll_rms * std::sqrt(2.0 / 3.0);
  const double shift = 2.0 * std::numbers::pi / 3.0;
  return {std::polar(peak, angle_a_rad), std::polar(peak, angle_a_rad - shift), std::polar(peak, angle_a_rad + shift)};
}

template class ControlledSource<1>;
template class ControlledSource<2>;
template class ControlledSource<3>;
template class SinusoidalVoltageSource<1>;
template class SinusoidalVoltageSource<2>;
template class SinusoidalVoltageSource<3>;

}  // namespace nmg::emt
