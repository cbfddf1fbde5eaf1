#pragma once
// Measurements at the PCC, sampled at the inner control rate and read by the agent at
// each control tick:
//   P, Q  instantaneous 3/2 (v_a i_a + v_b i_b), 3/2 (v_b i_a - v_a i_b) in alpha-beta
//         (= 3/2 (v_d i_d + v_q i_q), 3/2 (v_q i_d - v_d i_q) in any frame), low-pass
//         filtered at omega_c (Pogaku et al. 2007);
//   V     |v_alpha-beta| (peak phase for a balanced set), low-pass filtered;
//   (p, q, |v| and the PLL error first pass a notch at 2 f_nom: the negative-sequence
//   ripple of an unbalanced feeder, see notch_filter.hpp)
//   f     from a synchronous-reference-frame PLL: error v_q / max(|v|, v_min) (so the
//         loop gain does not depend on the amplitude, and stays bounded from a black
//         start), PI to omega, omega integrated to the PLL angle; omega low-pass filtered;
//   theta the PLL angle against the nominal-frequency frame, theta_pll - omega_nom t,
//         in (-pi, pi]: the PLL tracks the PCC voltage's positive-sequence angle without
//         steady-state error, so theta is the angle of the PCC fundamental relative to
//         omega_nom t (phase a: v_a = V cos(omega_nom t + theta)).
// The PLL keeps theta_pll - omega_nom t as its state, so no large angle accumulates.

#include "nmg/emt/types.hpp"
#include "nmg/inverter/first_order_filter.hpp"
#include "nmg/inverter/inverter_params.hpp"
#include "nmg/inverter/notch_filter.hpp"

namespace nmg::inverter {

struct Measurements {
  double p_w = 0.0;
  double q_var = 0.0;           ///< > 0: inductive (delivered to an RL load)
  double v_peak_v = 0.0;        ///< peak phase voltage magnitude
  double omega_rad_s = 0.0;
  double frequency_hz = 0.0;
  double theta_rad = 0.0;       ///< PCC angle against omega_nom t
};

class PccMeter {
 public:
  PccMeter(const MeasurementParams& p, const RatingBase& rating, double sample_s);

  /// One sample of the PCC voltages and the currents leaving the inverter there; t_s is
  /// the sample time and nominal_angle_rad = omega_nom t_s wrapped.
  void sample(const emt::Vec<3>& v_abc, const emt::Vec<3>& i_abc, double nominal_angle_rad);
  /// Sets every filter and the PLL to a steady state (initialization).
  void set_steady(const Measurements& m);
  const Measurements& value() const { return m_; }

 private:
  double sample_s_, omega_nom_rad_s_, kp_, ki_, v_min_v_;
  FirstOrderFilter p_filter_, q_filter_, v_filter_, omega_filter_;
  NotchFilter p_notch_, q_notch_, v_notch_, pll_error_notch_;
  double pll_offset_rad_ = 0.0;     // theta_pll - omega_nom t
  double pll_integral_rad_s_ = 0.0; // PI integrator: omega - omega_nom without the P part
  Measurements m_{};
};

}  // namespace nmg::inverter
