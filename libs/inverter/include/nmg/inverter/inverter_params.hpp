#pragma once
// Parameters of one grid-forming battery inverter: rating, DC link, LCL filter (per
// unit on the inverter rating), PWM, inner control and measurements. Every value the
// paper does not give is a documented, configurable choice (docs/inverter.md lists
// each with its unit, default and source); the SI quantities derive from these.

#include <numbers>

namespace nmg::inverter {

/// Per-unit bases of the inverter rating (AC side, phase quantities in peak values).
struct RatingBase {
  double rated_va = 1e6;       ///< three-phase apparent power
  double v_ll_rms = 480.0;     ///< line-to-line rms of the LV side
  double frequency_hz = 60.0;  ///< nominal frequency

  double omega_rad_s() const { return 2.0 * std::numbers::pi * frequency_hz; }
  /// Peak phase-to-neutral voltage base (391.9 V at 480 V).
  double v_peak_v() const;
  /// Peak phase current base, rated_va = 3/2 V_peak I_peak (1701 A at 1 MVA, 480 V).
  double i_peak_a() const;
  double z_ohm() const;  ///< V_peak / I_peak = V_ll^2 / S (0.2304 ohm)
  double l_h() const;    ///< z / omega (611 uH)
  double c_f() const;    ///< 1 / (omega z) (11.5 mF)
};

/// LCL filter in per unit of RatingBase. The capacitor star point floats (a
/// three-wire converter; the delta LV winding carries no zero sequence either).
struct LclFilterPu {
  double l_f = 0.08;   ///< inverter-side inductance (D'Arco et al. 2015)
  double r_f = 0.003;  ///< its resistance (D'Arco et al. 2015)
  double c_f = 0.074;  ///< filter capacitance (D'Arco et al. 2015)
  double r_d = 0.0;    ///< series damping resistance of C_f (0: none; the current loop damps)
  double l_g = 0.04;   ///< grid-side inductance (chosen: l_f / 2)
  double r_g = 0.0015; ///< its resistance (chosen: the same X/R as l_f)
};

/// LCL filter in SI units.
struct LclFilterSi {
  double l_f_h, r_f_ohm, c_f_f, r_d_ohm, l_g_h, r_g_ohm;
};

struct PwmParams {
  double carrier_hz = 10e3;  ///< triangle carrier (peak at t = 0)
};

/// Dual-loop control in dq (Pogaku et al. 2007 structure). The gains are given as
/// bandwidths so that they scale with the filter: k_pc = w_cc L_f, k_ic = z_c k_pc,
/// k_pv = w_vc C_f, k_iv = z_v k_pv.
struct InnerControlParams {
  /// Control sample period; rounded to the nearest whole number of EMT steps (at least
  /// one). 50 us = twice per 10 kHz carrier period (regular-sampled PWM at its peaks and
  /// valleys, where the inductor ripple crosses its mean).
  double sample_period_s = 50e-6;
  double current_bandwidth_rad_s = 7778.0;     ///< k_pc / L_f: Pogaku 10.5 ohm / 1.35 mH
  double current_integral_zero_rad_s = 1524.0; ///< k_ic / k_pc: Pogaku 16e3 / 10.5
  double voltage_bandwidth_rad_s = 1000.0;     ///< k_pv / C_f: Pogaku 0.05 S / 50 uF
  double voltage_integral_zero_rad_s = 250.0;  ///< k_iv / k_pv: chosen (double pole at 500 rad/s)
  double grid_current_feedforward = 0.75;      ///< F, share of i_g fed forward (Pogaku)
  double current_limit_pu = 1.2;               ///< |i_f ref| saturation, pu of i_peak_a
  /// Modulation limit of the bridge voltage reference magnitude, pu of V_dc / 2
  /// (1: the linear range of sine-triangle PWM).
  double modulation_limit = 1.0;
  /// Negative-sequence voltage regulation: a resonant term at twice the nominal frequency
  /// in the dq voltage loop (where the negative sequence of v_c appears), as a band-pass
  /// of peak gain negative_sequence_gain x k_pv added to the current reference. 0: off,
  /// the Pogaku structure, which holds only the positive sequence (chosen default: the
  /// paper's inverter model says nothing of it; docs/inverter.md).
  double negative_sequence_gain = 0.0;
  double negative_sequence_quality = 10.0;  ///< its band-pass quality factor (chosen: Q 2 went unstable at gain 4 in the joined NMG, Q 10 is stable at 5)
};

struct MeasurementParams {
  double pq_filter_rad_s = 31.4;   ///< P, Q low-pass corner (Pogaku et al. 2007)
  double v_filter_rad_s = 31.4;    ///< V magnitude and frequency low-pass corner (chosen)
  double pll_natural_rad_s = 2.0 * std::numbers::pi * 15.0;  ///< SRF-PLL (chosen)
  double pll_damping = 0.7071;
  /// Below this share of the rated voltage the PLL error is normalized by it, so that
  /// the loop gain stays bounded from a black start (chosen).
  double pll_min_v_pu = 0.05;
  /// Notch at twice the fundamental on p, q, |v| and the PLL error: rejects the ripple of
  /// the negative sequence of an unbalanced feeder (notch_filter.hpp). 0: off (chosen).
  double unbalance_notch_hz = 120.0;
  /// Its quality factor: 1 gives 35 dB at 1 Hz off the notch and 7 deg of lag at the
  /// PLL's 15 Hz (chosen).
  double unbalance_notch_quality = 1.0;
};

/// Where V, theta, f, P and Q are measured: at the filter capacitor (Pogaku's output
/// power: capacitor voltage times grid-side current) or at the LV terminal after L_g.
enum class PccPoint { filter_capacitor, lv_terminal };

struct InverterParams {
  RatingBase rating{};
  double v_dc_v = 850.0;  ///< ideal DC link (sine PWM at 480 V needs at least 784 V)
  LclFilterPu filter{};
  PwmParams pwm{};
  InnerControlParams control{};
  MeasurementParams measurement{};
  PccPoint pcc = PccPoint::filter_capacitor;

  LclFilterSi filter_si() const;
  /// Throws std::invalid_argument naming the first invalid field.
  void validate() const;
};

}  // namespace nmg::inverter
