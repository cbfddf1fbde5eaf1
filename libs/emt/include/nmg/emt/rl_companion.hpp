#pragma once
// Trapezoidal companion of N coupled series R-L branches: i(n+1) = G v(n+1) + ih(n).
//
// L form, v = R i + L di/dt:
//   G = (R + 2L/h)^-1,  B = G (2L/h - R),  ih(n) = G v(n) + B i(n).
// Gamma form, di/dt = Gamma (v - R i), with Gamma the inverse inductance matrix. It also
// holds when Gamma is singular, as for a transformer without magnetizing branch:
//   M = (I + h/2 Gamma R)^-1,  G = M h/2 Gamma,  B = M (I - h/2 Gamma R).
// Both reduce to the same update, so a line section and a transformer leg share it.
// Backward Euler at h/2 has the same G in both forms and the history ih(n) = B_be i(n),
// with B_be = G 2L/h = M = (I + B)/2 (from B = M (I - h/2 Gamma R) = 2M - I).

#include <Eigen/LU>

#include "nmg/emt/integration_rule.hpp"
#include "nmg/emt/types.hpp"

namespace nmg::emt {

template <int N>
class RlCompanion {
 public:
  /// Series R (ohm) and L (henry) matrices; R + 2L/h must be invertible.
  void configure_rl(const Mat<N>& r_ohm, const Mat<N>& l_h, double step_s) {
    const Mat<N> two_l_over_h = (2.0 / step_s) * l_h;
    g_s_ = (r_ohm + two_l_over_h).inverse();
    b_ = g_s_ * (two_l_over_h - r_ohm);
    form_ = Form::inductance;
    r_ohm_ = r_ohm;
    l_or_gamma_ = l_h;
    refresh_history();
  }

  /// Series R (ohm) and inverse inductance Gamma (1/henry).
  void configure_gamma(const Mat<N>& r_ohm, const Mat<N>& gamma_per_h, double step_s) {
    const Mat<N> half_h_gamma_r = 0.5 * step_s * gamma_per_h * r_ohm;
    const Mat<N> m = (Mat<N>::Identity() + half_h_gamma_r).inverse();
    g_s_ = m * (0.5 * step_s) * gamma_per_h;
    b_ = m * (Mat<N>::Identity() - half_h_gamma_r);
    form_ = Form::inverse_inductance;
    r_ohm_ = r_ohm;
    l_or_gamma_ = gamma_per_h;
    refresh_history();
  }

  const Mat<N>& conductance_s() const { return g_s_; }
  const Vec<N>& history_a() const { return ih_a_; }
  /// The history of the present state for a next step by `rule` (advance() leaves the
  /// trapezoidal one).
  void set_history_rule(IntegrationRule rule) {
    ih_a_ = rule == IntegrationRule::trapezoidal ? Vec<N>(g_s_ * v_v_ + b_ * i_a_) : Vec<N>(0.5 * (i_a_ + b_ * i_a_));
  }
  const Vec<N>& current_a() const { return i_a_; }

  /// After the solve: the new current and the history for the next step.
  [[gnu::always_inline]] void advance(const Vec<N>& v) {
    const Vec<N> gv = matvec<N>(g_s_, v);
    i_a_ = gv + ih_a_;
    v_v_ = v;
    ih_a_ = gv + matvec<N>(b_, i_a_);
  }

  void set_state(const Vec<N>& v, const Vec<N>& i) {
    v_v_ = v;
    i_a_ = i;
    refresh_history();
  }

  /// Sinusoidal steady state for the branch voltage phasor v: i(0) = Re(Y(j omega) v).
  void set_steady_state(const CVec<N>& v, double omega_rad_s) {
    set_state(v.real(), (admittance(omega_rad_s) * v).real());
  }

  /// Phasor admittance Y(j omega) of the branches (initialization and tests only).
  CMat<N> admittance(double omega_rad_s) const {
    using C = std::complex<double>;
    const C jw(0.0, omega_rad_s);
    if (form_ == Form::inductance) {
      const CMat<N> z = r_ohm_.template cast<C>() + jw * l_or_gamma_.template cast<C>();
      return z.inverse();
    }
    const CMat<N> a = jw * CMat<N>::Identity() + (l_or_gamma_ * r_ohm_).template cast<C>();
    return a.inverse() * l_or_gamma_.template cast<C>();
  }

 private:
  void refresh_history() { set_history_rule(IntegrationRule::trapezoidal); }

  Mat<N> g_s_ = Mat<N>::Zero();
  Mat<N> b_ = Mat<N>::Zero();
  Vec<N> i_a_ = Vec<N>::Zero();
  Vec<N> v_v_ = Vec<N>::Zero();
  Vec<N> ih_a_ = Vec<N>::Zero();
  // Parameters, kept for the phasor admittance.
  enum class Form { inductance, inverse_inductance };
  Form form_ = Form::inductance;
  Mat<N> r_ohm_ = Mat<N>::Zero();
  Mat<N> l_or_gamma_ = Mat<N>::Zero();
};

}  // namespace nmg::emt
