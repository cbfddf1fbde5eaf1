// PCC measurements: P and Q against their closed form on a known sinusoidal steady
// state, the low-pass step response, theta against a known phase offset, frequency.
#include <gtest/gtest.h>

#include "inverter_test_support.hpp"
#include "nmg/inverter/pcc_meter.hpp"

namespace nmg::inverter::test {
namespace {

emt::Vec<3> balanced_sample(double peak, double angle_rad) {
  return {peak * std::cos(angle_rad), peak * std::cos(angle_rad - 2.0 * kPi / 3.0),
          peak * std::cos(angle_rad + 2.0 * kPi / 3.0)};
}

TEST(PccMeasurement, PowerOfKnownSinusoidalSteadyStateMatchesDqDefinition) {
  const InverterParams p;
  const double ts = 50e-6, w = p.rating.omega_rad_s();
  const double v_peak = 385.0, i_peak = 1234.0, phi_v = 0.4, phi_i = -0.25;  // current lags by 0.65 rad
  // Independent: in a frame aligned with v, v_d = V, v_q = 0, i_d = I cos(phi_i - phi_v),
  // i_q = I sin(phi_i - phi_v); P = 3/2 (v_d i_d + v_q i_q), Q = 3/2 (v_q i_d - v_d i_q).
  const double v_d = v_peak, v_q = 0.0, i_d = i_peak * std::cos(phi_i - phi_v), i_q = i_peak * std::sin(phi_i - phi_v);
  const double p_expected = 1.5 * (v_d * i_d + v_q * i_q), q_expected = 1.5 * (v_q * i_d - v_d * i_q);
  PccMeter meter(p.measurement, p.rating, ts);
  for (int k = 0; k < 20000; ++k) {  // 1 s = 31 filter time constants: e^-31 ~ 3e-14
    const double t = k * ts;
    meter.sample(balanced_sample(v_peak, w * t + phi_v), balanced_sample(i_peak, w * t + phi_i),
                 wrap_to_pi(w * t));
  }
  EXPECT_NEAR(meter.value().p_w, p_expected, 1e-9 * std::abs(p_expected));
  EXPECT_NEAR(meter.value().q_var, q_expected, 1e-9 * std::abs(q_expected));
  EXPECT_GT(meter.value().q_var, 0.0);  // lagging current: inductive, positive Q
  EXPECT_NEAR(meter.value().v_peak_v, v_peak, 1e-9 * v_peak);
  EXPECT_NEAR(meter.value().theta_rad, phi_v, 1e-9);
  EXPECT_NEAR(meter.value().frequency_hz, 60.0, 1e-9);
}

TEST(PccMeasurement, PowerFilterStepResponseIsOneMinusExponential) {
  InverterParams p;
  p.measurement.unbalance_notch_hz = 0.0;  // the low-pass alone (the notch: notch_filter_test)
  const double ts = 50e-6, w = p.rating.omega_rad_s(), wc = p.measurement.pq_filter_rad_s;
  const double v_peak = 391.9, i_peak = 1000.0;
  const double p_final = 1.5 * v_peak * i_peak;  // in phase
  PccMeter meter(p.measurement, p.rating, ts);
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    const double t = k * ts;  // the current switches on at t = 0 (first sample)
    meter.sample(balanced_sample(v_peak, w * t), balanced_sample(i_peak, w * t), wrap_to_pi(w * t));
    // Sample k + 1 of the filter holds the input from sample 0 on: t_k = (k + 1) T.
    const double expected = p_final * (1.0 - std::exp(-wc * (k + 1) * ts));
    worst = std::max(worst, std::abs(meter.value().p_w - expected));
  }
  EXPECT_LT(worst, 1e-9 * p_final);  // exact ZOH discretization: round-off only
}

TEST(PccMeasurement, ThetaEqualsTheFormedPhaseOffsetWithinATenthOfADegree) {
  InverterParams p;
  const double step = 20e-6, f = p.rating.frequency_hz, w = p.rating.omega_rad_s();
  for (double delta_deg : {25.0, -140.0}) {
    LoadRig rig = make_load_rig(p, step, 0.6, 0.3);
    rig.inv->set_references(w, p.rating.v_peak_v(), delta_deg * kPi / 180.0);
    Waves v_c;
    const double t_window = 0.9;
    run(rig, 1.0, [&] {
      if (rig.sim->time_s() > t_window + 0.5 * step) v_c.push(node_voltages(*rig.sim, rig.inv->handles().filter_nodes));
    });
    // Independent: the angle of the capacitor voltage's fundamental (DFT) relative to
    // omega_nom t, v_a = V cos(omega t + theta).
    const double theta_dft_deg = std::arg(v_c.phasor(0, t_window + step, step, f)) * 180.0 / kPi;
    const double theta_meas_deg = rig.inv->measurements().theta_rad * 180.0 / kPi;
    std::printf("[ PccMeasurement ] delta %.1f deg: measured theta %.4f deg, DFT %.4f deg\n", delta_deg, theta_meas_deg,
                theta_dft_deg);
    EXPECT_NEAR(theta_meas_deg, delta_deg, 0.1);
    EXPECT_NEAR(theta_dft_deg, delta_deg, 0.1);
  }
}

TEST(PccMeasurement, FrequencyAndThetaFollowCommandedFrequencyOffset) {
  InverterParams p;
  const double step = 20e-6, w_nom = p.rating.omega_rad_s();
  LoadRig rig = make_load_rig(p, step, 0.6, 0.3);
  const double df_hz = 0.4, delta0 = 0.2;
  rig.inv->set_references(w_nom + 2.0 * kPi * df_hz, p.rating.v_peak_v(), delta0);
  run(rig, 1.0);
  const double t = rig.sim->time_s();
  EXPECT_NEAR(rig.inv->measurements().frequency_hz, 60.0 + df_hz, 1e-3);
  // theta ramps at the offset: delta0 + 2 pi df t, wrapped; the PLL follows a ramp
  // without error in steady state (type-2 loop) and the frequency filter does not enter.
  const double expected = wrap_to_pi(delta0 + 2.0 * kPi * df_hz * t);
  EXPECT_NEAR(wrap_to_pi(rig.inv->measurements().theta_rad - expected) * 180.0 / kPi, 0.0, 0.1);
}

}  // namespace
}  // namespace nmg::inverter::test
