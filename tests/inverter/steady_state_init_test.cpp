// Starting from the phasor steady state, the closed-loop inverter and the engine stay
// there: no start-up transient.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "inverter_test_support.hpp"
#include "nmg/inverter/inverter_with_transformer.hpp"

namespace nmg::inverter::test {
namespace {

using C = std::complex<double>;

TEST(SteadyStateInit, ClosedLoopStartsWithoutTransientOnRlLoad) {
  InverterParams p;
  const double step = 20e-6, f = p.rating.frequency_hz, w = p.rating.omega_rad_s(), v = p.rating.v_peak_v();
  const double delta = 0.35;
  LoadRig rig = make_load_rig(p, step, 0.6, 0.3);
  // Independent phasor answer for the grid-side current: V_c / (Z_g + Z_load).
  const LclFilterSi s = p.filter_si();
  const auto z = emt::PhaseImpedance::from_power(0.6e6 / 3.0, 0.3e6 / 3.0, 480.0 / std::sqrt(3.0), f);
  const C z_load = 1.0 / (1.0 / z.r_ohm + 1.0 / (C(0.0, 1.0) * w * z.l_h));
  const C v_c = std::polar(v, delta);
  const C i_g = v_c / (C(s.r_g_ohm, w * s.l_g_h) + z_load);
  rig.inv->initialize_steady_state(v, delta, i_g);
  std::vector<C> node_v(static_cast<std::size_t>(rig.sim->circuit().node_count()), 0.0);
  rig.inv->write_node_phasors(node_v);
  const C v_load = i_g * z_load;
  const C a = std::polar(1.0, -2.0 * kPi / 3.0);
  for (int k = 0; k < 3; ++k) node_v[static_cast<std::size_t>(rig.bus[static_cast<std::size_t>(k)])] = v_load * std::pow(a, k);
  rig.sim->initialize_from_phasors(node_v, f);

  double worst_i = 0.0, worst_p = 0.0;
  const double p_expected = 1.5 * (v_c * std::conj(i_g)).real();
  run(rig, 0.1, [&] {
    const double t = rig.sim->time_s();
    const double i_exact = (i_g * std::polar(1.0, w * t)).real();
    worst_i = std::max(worst_i, std::abs(rig.inv->handles().grid_inductor->series_current_a()[0] - i_exact));
    worst_p = std::max(worst_p, std::abs(rig.inv->measurements().p_w - p_expected));
  });
  std::printf("[ SteadyStateInit ] worst |i_g - steady state| %.2f A of %.0f A, worst |P - P0| %.3f %%\n", worst_i,
              std::abs(i_g), 100.0 * worst_p / p_expected);
  // 1 % of the current: what is left is the trapezoidal/ZOH phase error of the first
  // samples and the half-sample hold of the first modulation, not a start-up transient
  // (a start from rest overshoots by tens of percent).
  EXPECT_LT(worst_i, 0.01 * std::abs(i_g));
  EXPECT_LT(worst_p, 0.01 * p_expected);
}

TEST(SteadyStateInit, TransformerHelperGivesSinglePhaseLoadAReturnPath) {
  // Inverter + LCL + delta / grounded-wye transformer feeding one line-to-neutral load
  // on HV phase a: its current must be the HV voltage over its impedance.
  InverterParams p;
  const double step = 20e-6, f = p.rating.frequency_hz;
  GridFormingInverter inv(p, step);
  emt::Circuit c;
  const emt::Nodes<3> hv = c.add_three_phase_bus("hv");
  const StepUpTransformerParams tp;
  const InverterTransformerHandles h = add_inverter_with_transformer(c, inv, "ibr", hv, tp);
  const double r_load = 4160.0 * 4160.0 / 3.0 / 200e3;  // 200 kW line-to-neutral at 2.4 kV
  auto& load = c.add<emt::ImpedanceLoad<1>>(
      "load_a", emt::BranchTerminals<1>{{hv[0]}, {emt::kGround}},
      std::array{emt::PhaseImpedance{r_load, emt::PhaseImpedance::kAbsent, 0.0}});
  emt::Simulation sim(std::move(c), {step});
  inv.set_references(p.rating.omega_rad_s(), p.rating.v_peak_v(), 0.0);
  Waves v_hv;
  std::vector<double> i_load;
  const double t_window = 0.5;
  for (long n = 0; n < 30000; ++n) {
    inv.before_step(sim.time_s());
    sim.step();
    inv.after_step(sim);
    if (sim.time_s() > t_window + 0.5 * step) {
      v_hv.push(node_voltages(sim, h.hv_bus));
      i_load.push_back(load.current_a()[0]);
    }
  }
  const C v_a = v_hv.phasor(0, t_window + step, step, f);
  const C i_a = emt::fundamental_phasor(i_load, t_window + step, step, f);
  // Ohm's law on the load: it is really supplied between phase a and ground.
  EXPECT_NEAR(std::abs(i_a), std::abs(v_a) / r_load, 1e-3 * std::abs(v_a) / r_load);
  // Positive sequence at the HV bus: the regulated 1 pu times 4160 / 480, leading by
  // 30 degrees (delta_ab); 2 % for the drops over L_g and the transformer.
  const C a = std::polar(1.0, 2.0 * kPi / 3.0);
  const C v1 = (v_a + a * v_hv.phasor(1, t_window + step, step, f) + a * a * v_hv.phasor(2, t_window + step, step, f)) / 3.0;
  const C v2 = (v_a + a * a * v_hv.phasor(1, t_window + step, step, f) + a * v_hv.phasor(2, t_window + step, step, f)) / 3.0;
  std::printf("[ SteadyStateInit ] 0.2 pu line-to-neutral load on HV phase a: |I| %.2f A, V1 %.1f V peak at %.2f deg, "
              "V2 / V1 = %.1f %%\n",
              std::abs(i_a), std::abs(v1), std::arg(v1) * 180.0 / kPi, 100.0 * std::abs(v2) / std::abs(v1));
  EXPECT_NEAR(std::abs(v1), 4160.0 * std::sqrt(2.0 / 3.0), 0.02 * 4160.0 * std::sqrt(2.0 / 3.0));
  EXPECT_NEAR(std::arg(v1) * 180.0 / kPi, 30.0, 2.0);
}

}  // namespace
}  // namespace nmg::inverter::test
