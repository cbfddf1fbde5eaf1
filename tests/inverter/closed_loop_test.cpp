// Voltage and current loops: reference tracking within the bandwidth-derived settling
// time, and the current limiter holding the inverter current at its limit.
#include <gtest/gtest.h>

#include "inverter_test_support.hpp"
#include "nmg/emt/breaker.hpp"

namespace nmg::inverter::test {
namespace {

// 2 % settling time of the voltage loop with an ideal current loop and exact
// decoupling, on a load of conductance g_s of which the share F is fed forward:
//   C dv/dt = i_f - i_g,  i_f = F g v + k_pv e + k_iv int e  ->
//   V / V* = (k_pv s + k_iv) / (C s^2 + (k_pv + (1 - F) g) s + k_iv),
// step response 1 + sum_k N(p_k) / (C p_k prod_(j != k) (p_k - p_j)) e^{p_k t}, scanned
// for the last instant outside the 2 % band. Without load (g = 0) and z_v = w_vc / 4
// it is a double pole at w_vc / 2 (10.8 ms); the 25 % of the load current that is not
// fed forward slows the slow pole (Pogaku's F = 0.75).
double model_settling_time_s(const InverterParams& p, double g_s) {
  using C = std::complex<double>;
  const double c = p.filter_si().c_f_f;
  const double k_pv = p.control.voltage_bandwidth_rad_s * c, k_iv = p.control.voltage_integral_zero_rad_s * k_pv;
  const double b = k_pv + (1.0 - p.control.grid_current_feedforward) * g_s;
  // (a 1e-9 split keeps the residue formula valid at an exact double pole)
  const C disc = std::sqrt(C(b * b - 4.0 * c * k_iv, 0.0)) + 1e-9 * b;
  const C p1 = (-b + disc) / (2.0 * c), p2 = (-b - disc) / (2.0 * c);
  auto n = [&](C s) { return k_pv * s + k_iv; };
  const C r1 = n(p1) / (c * p1 * (p1 - p2)), r2 = n(p2) / (c * p2 * (p2 - p1));
  double settle = 0.0;
  for (double t = 0.0; t < 0.2; t += 1e-6)
    if (std::abs((r1 * std::exp(p1 * t) + r2 * std::exp(p2 * t)).real()) > 0.02) settle = t;
  return settle;
}

TEST(ClosedLoop, CapacitorVoltageTracksReferenceStepWithinBandwidthDerivedSettlingTime) {
  InverterParams p;
  const double step = 20e-6, w = p.rating.omega_rad_s(), v_nom = p.rating.v_peak_v();
  // Resistive, so that the model's load term g v is the whole load (an inductive part
  // adds a lightly damped ~55 Hz envelope swing of about 0.5 % that the model lacks).
  LoadRig rig = make_load_rig(p, step, 0.5, 0.0);
  rig.inv->set_references(w, 0.9 * v_nom, 0.0);
  run(rig, 0.3);
  const double t_step = rig.sim->time_s();
  rig.inv->set_references(w, 1.0 * v_nom, 0.0);
  std::vector<double> t, mag;
  run(rig, 0.1, [&] {
    t.push_back(rig.sim->time_s() - t_step);
    mag.push_back(space_vector_magnitude(node_voltages(*rig.sim, rig.inv->handles().filter_nodes)));
  });
  const double final_v = mag.back(), dv = 0.1 * v_nom;
  EXPECT_NEAR(final_v, v_nom, 1e-3 * v_nom);  // integral action: no steady-state error
  double settle = 0.0, peak = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (std::abs(mag[k] - final_v) > 0.02 * dv) settle = t[k];
    peak = std::max(peak, mag[k]);
  }
  const double overshoot = (peak - final_v) / dv;
  // The load's conductance at rated voltage: 0.5 pu.
  const double model = model_settling_time_s(p, 0.5 / p.rating.z_ohm());
  std::printf("[ ClosedLoop ] 10 %% voltage step on 0.5 pu resistive: 2 %% settling %.2f ms (loop model %.2f ms, "
              "no-load model %.2f ms), overshoot %.1f %%\n",
              1e3 * settle, 1e3 * model, 1e3 * model_settling_time_s(p, 0.0), 100.0 * overshoot);
  // Within 30 % of the model: the real current loop (w_cc / w_vc = 7.8), the 60 us
  // sampling and L_g are what the model leaves out.
  EXPECT_NEAR(settle, model, 0.3 * model);
  EXPECT_LT(overshoot, 0.2);
}

TEST(ClosedLoop, CurrentLimiterHoldsInverterCurrentAtLimitUnderHeavyLoad) {
  InverterParams p;
  const double step = 20e-6, w = p.rating.omega_rad_s(), f = p.rating.frequency_hz;
  LoadRig rig = make_load_rig(p, step, 2.5, 0.5);  // 2.5 pu: twice the 1.2 pu limit
  rig.inv->set_references(w, p.rating.v_peak_v(), 0.0);
  Waves i_f, v_c;
  const double t_window = 0.5;
  run(rig, 0.6, [&] {
    if (rig.sim->time_s() > t_window + 0.5 * step) {
      i_f.push(rig.inv->handles().bridge->current_a());
      v_c.push(node_voltages(*rig.sim, rig.inv->handles().filter_nodes));
    }
  });
  const double limit_a = p.control.current_limit_pu * p.rating.i_peak_a();
  EXPECT_TRUE(rig.inv->loops().current_limited());
  for (int k = 0; k < 3; ++k) {
    const double i_mag = std::abs(i_f.phasor(k, t_window + step, step, f));
    // The current PI integrates a dq constant: no steady error beyond the sampled
    // staircase (sinc, 2e-5) and the loop's rejection of the unbalance-free load: 0.5 %.
    EXPECT_NEAR(i_mag, limit_a, 5e-3 * limit_a) << "phase " << k;
    if (k == 0)
      std::printf("[ ClosedLoop ] limited current %.1f A peak (limit %.1f A), voltage sags to %.3f pu\n", i_mag, limit_a,
                  std::abs(v_c.phasor(0, t_window + step, step, f)) / p.rating.v_peak_v());
  }
  // The voltage sags far below the reference instead of the current growing.
  EXPECT_LT(std::abs(v_c.phasor(0, t_window + step, step, f)), 0.7 * p.rating.v_peak_v());
}

TEST(ClosedLoop, AntiWindupLetsVoltageRecoverQuicklyAfterLimitIsReleased) {
  InverterParams p;
  const double step = 20e-6, w = p.rating.omega_rad_s(), v_nom = p.rating.v_peak_v();
  // 0.5 pu load, plus 2.5 pu behind a breaker: 0.3 s in the current limit, then the
  // heavy load is dropped and the voltage must come back to 1 pu.
  emt::Breaker<3>* brk = nullptr;
  LoadRig rig = make_load_rig(p, step, 0.5, 0.0, [&](emt::Circuit& c, const emt::Nodes<3>& bus) {
    const emt::Nodes<3> heavy = c.add_three_phase_bus("heavy");
    const emt::NodeIndex n = c.add_node("heavy.n");
    const auto z = emt::PhaseImpedance::from_power(2.5e6 / 3.0, 0.0, 480.0 / std::sqrt(3.0), 60.0);
    c.add<emt::ImpedanceLoad<3>>("heavy", emt::wye_terminals<3>(heavy, n), std::array{z, z, z});
    brk = &c.add<emt::Breaker<3>>("brk", bus, heavy, true);
  });
  rig.inv->set_references(w, v_nom, 0.0);
  run(rig, 0.3);
  EXPECT_TRUE(rig.inv->loops().current_limited());
  rig.sim->set_switch(*brk, false);
  const double t_release = rig.sim->time_s();
  double settle = 0.0, peak = 0.0;
  run(rig, 0.2, [&] {
    const double v = space_vector_magnitude(node_voltages(*rig.sim, rig.inv->handles().filter_nodes));
    peak = std::max(peak, v);
    if (std::abs(v - v_nom) > 0.02 * v_nom) settle = rig.sim->time_s() - t_release;
  });
  const double model = model_settling_time_s(p, 0.5 / p.rating.z_ohm());
  std::printf("[ ClosedLoop ] load drop after 0.3 s in the current limit: within 2 %% of 1 pu after %.2f ms "
              "(step model %.2f ms), peak %.3f pu\n",
              1e3 * settle, 1e3 * model, peak / v_nom);
  // Without anti-windup the voltage integrator would gain k_iv * 0.5 pu * 0.3 s, about
  // 7 pu of current, and hold the bridge at its modulation limit for hundreds of ms
  // while unwinding. With back-calculation the release is a large-signal step (0.49 ->
  // 1 pu, partly through the current limit again): back within 2 % in 3 step-model
  // times, with a peak below 1.2 pu (measured 1.13 pu).
  EXPECT_LT(settle, 3.0 * model);
  EXPECT_LT(peak, 1.2 * v_nom);
}

}  // namespace
}  // namespace nmg::inverter::test
