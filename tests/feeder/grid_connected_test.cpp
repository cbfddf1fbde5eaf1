// Acceptance tests of issue 3 for the feeder's EMT circuit: the grid-connected IEEE 123 feeder
// (Vsource at 150, regulators at the published taps, constant-impedance loads) in EMT against
// the phasor power flow of the same circuit, a second and independent method.
#include <gtest/gtest.h>

#include <cmath>

#include "feeder_test_support.hpp"
#include "nmg/feeder/assembled_circuit.hpp"
#include "nmg/feeder/power_accounting.hpp"
#include "nmg/feeder/steady_state.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::feeder::test {
namespace {

// The acceptance band. What the EMT can reach: the trapezoidal rule's error on a 60 Hz
// mode is (w h)^2 / 12 = 4.7e-6 at h = 20 us; the two models are otherwise the same circuit
// (phasor_equivalent_network gives the phasor solver the EMT's 1 mOhm breakers).
constexpr double kPhasorTolerance = 5e-3;
constexpr double kPowerBalanceTolerance = 1e-3;

struct GridCase {
  AssembledCircuit circuit;
  powerflow::PowerFlowResult phasor;
};

GridCase grid_connected_case() {
  const network::Network net = ieee123_at_published_taps();
  const AssemblyOptions options;
  GridCase c{build_emt_circuit(net, options), {}};
  c.phasor = powerflow::solve(phasor_equivalent_network(net, options), {.constant_impedance_loads = true});
  return c;
}

TEST(GridConnectedFeeder, EmtSteadyStateMatchesPhasorPowerFlowOnEveryNodePhase) {
  GridCase c = grid_connected_case();
  const std::vector<std::complex<double>> want = steady_state_phasors(c.circuit.description, c.phasor);
  emt::Simulation sim(std::move(c.circuit.circuit), {.step_s = kStep_s});
  sim.initialize_from_phasors(want, 60.0);

  const Deviation first = worst_deviation(c.circuit.description, run_and_take_phasors(sim, kThreeCycles), want);
  report("EMT vs phasor, cycles 0-3, worst node-phase (" + std::to_string(first.nodes) + " compared)", first.worst,
         kPhasorTolerance, first.where);
  EXPECT_LT(first.worst, kPhasorTolerance) << first.where;
  EXPECT_GE(first.nodes, 278);  // every node-phase of the feeder (278 in the power flow) and the dummy tie ends

  // Stays there: 0.5 s later (30 cycles), the same phasors.
  for (int k = 0; k < 30 * kThreeCycles / 3; ++k) sim.step();
  const Deviation later = worst_deviation(c.circuit.description, run_and_take_phasors(sim, kThreeCycles), want);
  report("EMT vs phasor, cycles 33-36, worst node-phase", later.worst, kPhasorTolerance, later.where);
  EXPECT_LT(later.worst, kPhasorTolerance) << later.where;
}

TEST(GridConnectedFeeder, SourcePowerEqualsLoadsPlusLosses) {
  GridCase c = grid_connected_case();
  emt::Simulation sim(std::move(c.circuit.circuit), {.step_s = kStep_s});
  sim.initialize_from_phasors(steady_state_phasors(c.circuit.description, c.phasor), 60.0);
  const PowerBreakdown p = average_power(c.circuit, sim, kThreeCycles);

  const double losses_w = p.lines_w + p.switches_w + p.transformers_w + p.resistors_w;
  std::cout << "[ measured ] source " << p.sources_w / 1e3 << " kW = loads " << p.loads_w / 1e3 << " kW + losses "
            << losses_w / 1e3 << " kW (lines " << p.lines_w / 1e3 << ", transformers " << p.transformers_w / 1e3
            << ") + capacitors " << p.capacitors_w / 1e3 << " kW\n";
  // The losses are about 3 % of the load, so a 0.1 % balance does see them.
  EXPECT_GT(losses_w, 0.02 * p.loads_w);
  const double imbalance = std::abs(p.sources_w - p.absorbed_w()) / p.sources_w;
  report("power balance |P_source - (P_loads + losses)| / P_source", imbalance, kPowerBalanceTolerance);
  EXPECT_LT(imbalance, kPowerBalanceTolerance);

  // Independent answer: the phasor solver's source power.
  const double vs_phasor = std::abs(p.sources_w - c.phasor.source_power_va.real()) / c.phasor.source_power_va.real();
  report("EMT source power vs phasor source power", vs_phasor, kPowerBalanceTolerance);
  EXPECT_LT(vs_phasor, kPowerBalanceTolerance);
}

}  // namespace
}  // namespace nmg::feeder::test
