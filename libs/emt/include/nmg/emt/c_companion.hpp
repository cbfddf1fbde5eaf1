#pragma once
// Trapezoidal companion of an N x N (nodal) capacitance matrix C:
//   i(n+1) = G v(n+1) + ih(n),  G = 2C/h,  ih(n) = -(G v(n) + i(n)).
// Backward Euler at h/2 has the same G = C/(h/2) and the history ih(n) = -G v(n).

#include "nmg/emt/integration_rule.hpp"
#include "nmg/emt/types.hpp"

namespace nmg::emt {

template <int N>
class CCompanion {
 public:
  void configure(const Mat<N>& c_f, double step_s) {
    c_f_ = c_f;
    g_s_ = (2.0 / step_s) * c_f;
    refresh_history();
  }

  const Mat<N>& conductance_s() const { return g_s_; }
  const Vec<N>& history_a() const { return ih_a_; }
  /// The history of the present state for a next step by `rule` (advance() leaves the
  /// trapezoidal one).
  void set_history_rule(IntegrationRule rule) {
    ih_a_ = rule == IntegrationRule::trapezoidal ? Vec<N>(-(g_s_ * v_v_ + i_a_)) : Vec<N>(-(g_s_ * v_v_));
  }
  const Vec<N>& current_a() const { return i_a_; }
  const Vec<N>& voltage_v() const { return v_v_; }

  [[gnu::always_inline]] void advance(const Vec<N>& v) {
    const Vec<N> gv = matvec<N>(g_s_, v);
    i_a_ = gv + ih_a_;
    v_v_ = v;
    ih_a_ = -(gv + i_a_);
  }

  void set_state(const Vec<N>& v, const Vec<N>& i) {
    v_v_ = v;
    i_a_ = i;
    refresh_history();
  }

  /// Sinusoidal steady state for the voltage phasor v: i = j omega C v.
  void set_steady_state(const CVec<N>& v, double omega_rad_s) {
    const CVec<N> i = std::complex<double>(0.0, omega_rad_s) * (c_f_.template cast<std::complex<double>>() * v);
    set_state(v.real(), i.real());
  }

 private:
  void refresh_history() { set_history_rule(IntegrationRule::trapezoidal); }

  Mat<N> g_s_ = Mat<N>::Zero();
  Vec<N> i_a_ = Vec<N>::Zero();
  Vec<N> v_v_ = Vec<N>::Zero();
  Vec<N> ih_a_ = Vec<N>::Zero();
  Mat<N> c_f_ = Mat<N>::Zero();  // parameter, initialization only
};

}  // namespace nmg::emt
