// The negative-sequence reference (the tie unbalance matching's actuator): the
// capacitor voltage's V2/V1, found by a DFT of each phase and the sequence
// transform written out here, follows the reference; zero reference, no V2.
#include <gtest/gtest.h>

#include <array>
#include <complex>

#include "inverter_test_support.hpp"

namespace nmg::inverter::test {
namespace {

// V2/V1 of the capacitor voltage over the last three cycles of `seconds` of run
// (three cycles: a whole number of 20 us steps at 60 Hz).
std::complex<double> capacitor_unbalance(LoadRig& rig, double seconds, double f_hz, double* v1_peak = nullptr) {
  const double h = rig.sim->step_s();
  const auto cycle = static_cast<long>(std::llround(3.0 / (f_hz * h)));
  run(rig, seconds - static_cast<double>(cycle) * h);
  Waves v;
  const double t0 = rig.sim->time_s() + h;  // the first sample pushed below is taken after the next step
  run(rig, static_cast<double>(cycle) * h, [&] { v.push(node_voltages(*rig.sim, rig.inv->handles().filter_nodes)); });
  std::array<std::complex<double>, 3> x;
  for (int k = 0; k < 3; ++k) x[static_cast<std::size_t>(k)] = v.phasor(k, t0, h, f_hz);
  const std::complex<double> a = std::polar(1.0, 2.0 * kPi / 3.0);
  const std::complex<double> v1 = (x[0] + a * x[1] + a * a * x[2]) / 3.0;
  const std::complex<double> v2 = (x[0] + a * a * x[1] + a * x[2]) / 3.0;
  if (v1_peak) *v1_peak = std::abs(v1);
  return v2 / v1;
}

// The tracking a loop model predicts, with an ideal current loop: in the dq frame the
// negative sequence is a term at s = -j 2 omega, and the capacitor equation with the
// decoupling, the C_f dv*/dt feed-forward and the share F of i_g fed forward gives
//   (C s + PI(s)) (V* - V) = (1 - F) Y_g V,   PI(s) = k_pv + k_iv / s,
// Y_g = conj(Y) of the load behind L_g (a negative-sequence phasor is conjugated in dq).
// The 25 % of the load's negative-sequence current that is not fed forward is what the
// voltage PI, without integral action at 2 omega, leaves as an error.
std::complex<double> model_tracking(const InverterParams& p, double p_pu, double q_pu) {
  const LclFilterSi f = p.filter_si();
  const double w = p.rating.omega_rad_s(), z_base = p.rating.z_ohm();
  const std::complex<double> y_load = std::complex<double>(p_pu, -q_pu) / z_base;  // R || L at rated V
  const std::complex<double> y_g = 1.0 / (std::complex<double>(f.r_g_ohm, w * f.l_g_h) + 1.0 / y_load);
  const std::complex<double> s(0.0, -2.0 * w);
  const double k_pv = p.control.voltage_bandwidth_rad_s * f.c_f_f;
  const double k_iv = p.control.voltage_integral_zero_rad_s * k_pv;
  const std::complex<double> h =
      1.0 / (1.0 + (1.0 - p.control.grid_current_feedforward) * std::conj(y_g) / (f.c_f_f * s + k_pv + k_iv / s));
  return std::conj(h);  // back from the dq term to V2/V1
}

TEST(UnbalanceReference, CapacitorVoltageTakesTheCommandedV2OverV1AsTheLoopModelPredicts) {
  InverterParams p;
  const double step = 20e-6, w = p.rating.omega_rad_s(), v_nom = p.rating.v_peak_v();
  const double p_pu = 0.5, q_pu = 0.2;
  const std::complex<double> model = model_tracking(p, p_pu, q_pu);
  for (const std::complex<double> n : {std::polar(0.03, 0.7), std::polar(0.02, -2.5)}) {
    LoadRig rig = make_load_rig(p, step, p_pu, q_pu);
    rig.inv->set_references(w, v_nom, 0.3);
    rig.inv->set_unbalance_reference(n);
    double v1 = 0.0;
    const std::complex<double> measured = capacitor_unbalance(rig, 0.4, p.rating.frequency_hz, &v1);
    const std::complex<double> ratio = measured / n;
    std::printf("[ UnbalanceReference ] commanded %.4f at %.1f deg: measured %.4f at %.1f deg (x %.3f at %.1f deg; "
                "loop model x %.3f at %.1f deg), |V1| %.4f pu\n",
                std::abs(n), std::arg(n) * 180.0 / kPi, std::abs(measured), std::arg(measured) * 180.0 / kPi,
                std::abs(ratio), std::arg(ratio) * 180.0 / kPi, std::abs(model), std::arg(model) * 180.0 / kPi,
                v1 / v_nom);
    // Within 10 % of the model's phasor: the real current loop and the 60 us sampling
    // are what it leaves out. The tie matching closes its loop on the tie, so it needs
    // the direction (well inside 90 deg), not unit gain.
    EXPECT_LT(std::abs(ratio - model), 0.1 * std::abs(model));
    EXPECT_NEAR(v1, v_nom, 2e-3 * v_nom);
  }
}

TEST(UnbalanceReference, ZeroReferenceOnABalancedLoadGivesNoNegativeSequence) {
  InverterParams p;
  LoadRig rig = make_load_rig(p, 20e-6, 0.5, 0.2);
  rig.inv->set_references(p.rating.omega_rad_s(), p.rating.v_peak_v(), 0.0);
  EXPECT_LT(std::abs(capacitor_unbalance(rig, 0.4, p.rating.frequency_hz)), 1e-4);
}

}  // namespace
}  // namespace nmg::inverter::test
