// Breaker closing against the analytic inrush, and refactoring after breaker events
// against circuits built from scratch in the final topology.
#include <gtest/gtest.h>

#include "emt_test_support.hpp"
#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"
#include "overhead_line_data.hpp"

namespace nmg::emt::test {
namespace {

using C = std::complex<double>;

// Two sources e1, e2 (peak phasors) tied through R, L and an open breaker, in steady
// state; the breaker closes. With t* the closing instant,
//   i(t) = i_ss(t) + (i(t*) - i_ss(t*)) exp(-(t - t*)/tau),  i_ss = Re(dE/Z exp(jwt)).
// The trapezoidal rule integrates the jump of the inductor voltage between the last open
// sample t_n and the first closed one as a ramp: t* = t_n + h/2 to O(h^2). Critical
// damping adjustment integrates the closed circuit over the whole step in two
// backward-Euler half steps: t* = t_n, with a local error of order h^2 in that step only.
void check_inrush_against_analytic(SwitchingDamping damping, double closing_delay_steps) {
  constexpr double r_ohm = 0.5, l_h = 5e-3, h_s = 10e-6;
  const C e1 = std::polar(1000.0, 0.0);
  const C e2 = std::polar(900.0, -20.0 * kPi / 180.0);
  const BreakerParameters bp{};
  Circuit circuit;
  const NodeIndex s1 = circuit.add_node("s1"), m = circuit.add_node("m"), n = circuit.add_node("n"),
                  s2 = circuit.add_node("s2");
  circuit.add<SinusoidalVoltageSource<1>>("e1", Nodes<1>{s1}, Nodes<1>{kGround}, CVec<1>(e1), kF60);
  circuit.add<SinusoidalVoltageSource<1>>("e2", Nodes<1>{s2}, Nodes<1>{kGround}, CVec<1>(e2), kF60);
  circuit.add<Resistor>("r", s1, m, r_ohm);
  auto& l = circuit.add<Inductor>("l", m, n, l_h);
  auto& brk = circuit.add<Breaker<1>>("brk", Nodes<1>{n}, Nodes<1>{s2}, false, bp);
  Simulation sim(std::move(circuit), {.step_s = h_s, .switching_damping = damping});

  // Open steady state (the 1 MOhm of the open breaker carries about 0.4 mA).
  const C z_open = r_ohm + C(0, kW60 * l_h) + bp.open_r_ohm;
  const C i_open = (e1 - e2) / z_open;
  const std::vector<C> v0 = {e1, e1 - r_ohm * i_open, e2 + bp.open_r_ohm * i_open, e2};
  sim.initialize_from_phasors(v0, kF60);
  const double r_total = r_ohm + bp.closed_r_ohm;
  const C i_ss = (e1 - e2) / (r_total + C(0, kW60 * l_h));
  // Close at the worst instant for the DC offset: i_ss at its peak, in the second cycle.
  const auto open_steps = static_cast<int>(std::round((4 * kPi - std::arg(i_ss)) / kW60 / h_s));
  for (int k = 0; k < open_steps; ++k) sim.step();
  sim.set_switch(brk, true);
  const double tau = l_h / r_total;
  const double t_close = sim.time_s() + closing_delay_steps * h_s;
  auto steady = [&](double t) { return (i_ss * std::polar(1.0, kW60 * t)).real(); };
  const double i_at_close = (i_open * std::polar(1.0, kW60 * t_close)).real();
  const double offset = i_at_close - steady(t_close);

  double err = 0.0, peak_emt = 0.0, peak_analytic = 0.0;
  for (int k = 0; k < 6000; ++k) {  // 60 ms = 6 tau
    sim.step();
    const double t = sim.time_s();
    const double analytic = steady(t) + offset * std::exp(-(t - t_close) / tau);
    err = std::max(err, std::abs(l.current_a() - analytic));
    peak_emt = std::max(peak_emt, std::abs(l.current_a()));
    peak_analytic = std::max(peak_analytic, std::abs(analytic));
  }
  EXPECT_EQ(sim.stats().refactorizations, 1);
  // The offset is large: this is an inrush, not a steady state.
  EXPECT_GT(std::abs(offset), 0.8 * std::abs(i_ss));
  // Errors: the closing instant to O(h^2) and the steady-state warping (wh)^2/12, both
  // of order 1e-6 of the peak; tolerance 10 times their sum.
  const double tol = 10.0 * peak_analytic * (trapezoidal_relative_error(kW60 * h_s) + std::pow(h_s / tau, 2));
  const std::string rule = damping == SwitchingDamping::none ? "trapezoidal" : "CDA";
  report(rule + " inrush max error A (peak " + std::to_string(peak_analytic) + " A)", err, tol);
  EXPECT_LT(err, tol);
  EXPECT_NEAR(peak_emt, peak_analytic, tol);
}

TEST(BreakerClosing, InrushIsSteadyStatePlusDecayingOffsetOfAnalyticSolution) {
  check_inrush_against_analytic(SwitchingDamping::critical_damping_adjustment, 0.0);
}

TEST(BreakerClosing, TrapezoidalInrushIsTheAnalyticSolutionClosedHalfAStepLater) {
  check_inrush_against_analytic(SwitchingDamping::none, 0.5);
}

// Source -> line -> bus m (load) -> breaker -> bus n (load) -> line -> bus r (load).
struct Feeder {
  explicit Feeder(bool closed, SimulationOptions options = {.step_s = 20e-6}) {
    Circuit c;
    const Nodes<3> s = c.add_three_phase_bus("s"), m = c.add_three_phase_bus("m"), n = c.add_three_phase_bus("n"),
                   r = c.add_three_phase_bus("r");
    c.add<SinusoidalVoltageSource<3>>("source", s, ground_nodes<3>(), balanced_phasors(4160.0, 0.1), kF60);
    const auto line = LineParameters<3>::per_length(config1_r_ohm_per_mile(), config1_x_ohm_per_mile(),
                                                    config1_c_f_per_mile(), 0.5, kF60);
    c.add<LineSection<3>>("l1", s, m, line);
    c.add<LineSection<3>>("l2", n, r, line);
    const auto z = PhaseImpedance::from_power(100e3, 40e3, 2400.0, kF60);
    const auto z_unbalanced = PhaseImpedance::from_power(60e3, 10e3, 2400.0, kF60);
    c.add<ImpedanceLoad<3>>("load_m", wye_terminals<3>(m, kGround), std::array{z, z, z_unbalanced});
    c.add<ImpedanceLoad<3>>("load_n", wye_terminals<3>(n, kGround), std::array{z_unbalanced, z, z});
    c.add<ImpedanceLoad<3>>("load_r", delta_terminals(r), std::array{z, z_unbalanced, z});
    breaker = &c.add<Breaker<3>>("brk", m, n, closed);
    bus_r = r;
    sim = std::make_unique<Simulation>(std::move(c), options);
  }
  std::unique_ptr<Simulation> sim;
  Breaker<3>* breaker;
  Nodes<3> bus_r;
};

double max_rel_difference(const Feeder& a, const Feeder& b) {
  double diff = 0.0, scale = 0.0;
  for (std::size_t k = 0; k < a.sim->solution().size(); ++k) {
    diff = std::max(diff, std::abs(a.sim->solution()[k] - b.sim->solution()[k]));
    scale = std::max(scale, std::abs(b.sim->solution()[k]));
  }
  return diff / scale;
}

void run_both(Feeder& a, Feeder& b, int steps, double& worst) {
  for (int k = 0; k < steps; ++k) {
    a.sim->step();
    b.sim->step();
    worst = std::max(worst, max_rel_difference(a, b));
  }
}

TEST(BreakerRefactor, AfterOpenCloseOpenSolutionMatchesCircuitBuiltOpen) {
  Feeder switched(true);
  Feeder reference(false);
  double worst = 0.0;
  for (bool closed : {false, true, false}) {
    switched.sim->set_switch(*switched.breaker, closed);
    switched.sim->step();  // the event is applied here
  }
  EXPECT_EQ(switched.sim->stats().refactorizations, 3);
  // Each CSC entry is re-summed in its original order: the matrices are bit-identical.
  ASSERT_EQ(switched.sim->system().values().size(), reference.sim->system().values().size());
  for (std::size_t k = 0; k < reference.sim->system().values().size(); ++k) {
    ASSERT_EQ(switched.sim->system().values()[k], reference.sim->system().values()[k]) << "entry " << k;
  }
  // Same start, same topology: the waveforms agree to rounding (the pivot order of the
  // refactored LU is that of the closed matrix, so not bit for bit).
  switched.sim->initialize_zero_state();
  reference.sim->initialize_zero_state();
  run_both(switched, reference, 3000, worst);
  report("open/close/open vs built open, max relative difference", worst, 1e-10);
  EXPECT_LT(worst, 1e-10);
  // Downstream of the open breaker the feeder is dead (1 MOhm leak only).
  EXPECT_LT(std::abs(switched.sim->node_voltage_v(switched.bus_r[0])), 1.0);
}

TEST(BreakerRefactor, ReclosedBreakerMatchesCircuitBuiltClosed) {
  Feeder switched(false);
  Feeder reference(true);
  switched.sim->set_switch(*switched.breaker, true);
  switched.sim->step();
  switched.sim->initialize_zero_state();
  reference.sim->initialize_zero_state();
  double worst = 0.0;
  run_both(switched, reference, 3000, worst);
  report("reclosed vs built closed, max relative difference", worst, 1e-10);
  EXPECT_LT(worst, 1e-10);
  EXPECT_GT(std::abs(switched.sim->node_voltage_v(switched.bus_r[0])), 1000.0);
  EXPECT_EQ(switched.sim->stats().fresh_factorizations, 0);
}

// A refactorization whose klu_rcond falls below fresh_factorization_rcond_ratio times
// that of the last fresh factorization is factored afresh (new pivot order). With the
// ratio at 1 any drop qualifies, and closing lowers rcond (the 1 mOhm poles join the
// matrix). A fresh factorization of the matrix bit-identical to the one built closed
// gives the same factors as that one: the waveforms then agree bit for bit, where the
// refactored LU of ReclosedBreakerMatchesCircuitBuiltClosed agrees to rounding only.
TEST(BreakerRefactor, RefactorizationBelowTheRcondRatioIsFactoredAfreshAndMatchesCircuitBuiltClosed) {
  Feeder switched(false, {.step_s = 20e-6, .fresh_factorization_rcond_ratio = 1.0});
  Feeder reference(true);
  const double open_rcond = switched.sim->stats().rcond;
  switched.sim->set_switch(*switched.breaker, true);
  switched.sim->step();
  report("closing: rcond after / before (the default ratio for a fresh factorization)",
         switched.sim->stats().rcond / open_rcond, SimulationOptions{}.fresh_factorization_rcond_ratio);
  ASSERT_LT(switched.sim->stats().rcond, open_rcond);  // the premise: the closing lowers rcond
  EXPECT_EQ(switched.sim->stats().refactorizations, 1);
  EXPECT_EQ(switched.sim->stats().fresh_factorizations, 1);
  EXPECT_EQ(switched.sim->stats().rcond, reference.sim->stats().rcond);
  switched.sim->initialize_zero_state();
  reference.sim->initialize_zero_state();
  double worst = 0.0;
  run_both(switched, reference, 3000, worst);
  report("fresh factorization after reclosing vs built closed, max relative difference", worst, 0.0);
  EXPECT_EQ(worst, 0.0);
  EXPECT_GT(std::abs(switched.sim->node_voltage_v(switched.bus_r[0])), 1000.0);
}

}  // namespace
}  // namespace nmg::emt::test
