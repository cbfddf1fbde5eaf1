#pragma once
// Outer voltage and inner current loops in the dq frame of the reference angle
// (Pogaku et al. 2007 structure), with feed-forward and decoupling:
//   C_f dv/dt = i_f - i_g  ->  i_f* = F i_g + omega C_f (-v_q, v_d) + PI_v(v* - v),
//                             |i_f*| limited to the current limit (anti-windup);
//   L_f di/dt = e - v - R_f i  ->  e* = v + omega L_f (-i_q, i_d) + PI_c(i_f* - i_f),
//                             |e*| limited to the modulation limit times V_dc / 2.
// Gains from the loop bandwidths: k_pc = w_cc L_f, k_ic = z_c k_pc, k_pv = w_vc C_f,
// k_iv = z_v k_pv. With an ideal current loop the voltage loop's closed loop is
// (w_vc s + w_vc z_v) / (s^2 + w_vc s + w_vc z_v): a double pole at w_vc / 2 for the
// default z_v = w_vc / 4 (see docs/inverter.md for the settling time it implies).
// Optionally i_f* also gets k_neg k_pv BP_2w(v* - v): the negative sequence of v_c is a
// 2 f ripple in this frame, and the band-pass drives it toward zero.

#include "nmg/inverter/dq_pi_controller.hpp"
#include "nmg/inverter/inverter_params.hpp"
#include "nmg/inverter/notch_filter.hpp"

namespace nmg::inverter {

/// Filter signals in the reference dq frame: capacitor voltage, inverter-side and
/// grid-side currents.
struct FilterSignals {
  Vec2 v_c, i_f, i_g;
};

class InnerLoops {
 public:
  InnerLoops(const InverterParams& p, double sample_s);

  /// One control sample: bridge voltage reference (dq, peak volts). v_ref_rate, the rate of
  /// change of v_ref in this frame (V/s), feeds its capacitor current C_f dv*/dt forward.
  Vec2 step(Vec2 v_ref, const FilterSignals& s, double omega_rad_s, Vec2 v_ref_rate = {});
  /// Sets the integrators so that step() returns e_dq with zero errors in this state.
  void set_steady(const FilterSignals& s, Vec2 e_dq, double omega_rad_s);

  bool current_limited() const { return voltage_pi_.limited(); }
  bool modulation_limited() const { return current_pi_.limited(); }
  Vec2 current_reference_a() const { return i_ref_; }
  double current_limit_a() const { return i_limit_a_; }
  const DqPiGains& voltage_gains() const { return voltage_pi_.gains(); }
  const DqPiGains& current_gains() const { return current_pi_.gains(); }

 private:
  Vec2 voltage_feedforward(const FilterSignals& s, double omega_rad_s) const;
  Vec2 negative_sequence_term(Vec2 v_error);
  Vec2 current_feedforward(const FilterSignals& s, double omega_rad_s) const;

  double l_f_h_, c_f_f_, feedforward_, i_limit_a_, e_limit_v_;
  DqPiController voltage_pi_, current_pi_;
  // Band-pass at 2 f_nom = the error minus its notch; off when the gain is 0.
  double k_neg_;
  NotchFilter neg_notch_d_, neg_notch_q_;
  Vec2 i_ref_{};
};

}  // namespace nmg::inverter
