// The islanded network of microgrids (Sw1 open, the six breakers open, one stub source per
// microgrid behind its delta / grounded-wye transformer) in EMT against the phasor solver,
// then with every breaker closed: the seven sources share the whole network.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "feeder_test_support.hpp"
#include "nmg/feeder/nmg_network.hpp"
#include "nmg/feeder/power_accounting.hpp"
#include "nmg/feeder/steady_state.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::feeder::test {
namespace {

constexpr double kPhasorTolerance = 5e-3;  // the band, as for the grid-connected case
// Every microgrid energized: each node within 10 % of nominal. A dead island would read ~0
// (its only paths are 1 MOhm open breakers); a single-phase load without a return path would
// sit far off nominal.
constexpr double kEnergizedBand_pu = 0.10;

NmgLayout layout_with_breakers(bool closed) {
  NmgLayout l = ieee123_nmg7_layout();
  for (InterMgBreaker& b : l.breakers) b.closed = closed;
  return l;
}

struct NmgCase {
  NmgNetwork nmg;
  AssembledCircuit circuit;
  powerflow::PowerFlowResult phasor;
};

NmgCase nmg_case(bool breakers_closed) {
  NmgNetwork nmg = build_nmg_network(ieee123_at_published_taps(), layout_with_breakers(breakers_closed));
  AssembledCircuit circuit = build_emt_circuit(nmg.network);
  powerflow::PowerFlowResult phasor =
      powerflow::solve(phasor_equivalent_network(nmg.network), {.constant_impedance_loads = true});
  return {std::move(nmg), std::move(circuit), std::move(phasor)};
}

// Power each stub source delivers, from the phasor solution (second method): E conj(I) with
// I = (E - V) / (j x) through the source's reactance.
std::vector<double> phasor_stub_power_w(const NmgCase& c) {
  std::vector<double> out;
  for (const Microgrid& mg : c.nmg.layout.microgrids) {
    const network::VoltageSource* src = nullptr;
    for (const network::VoltageSource& s : c.nmg.network.sources)
      if (s.name == slot_name(mg.name)) src = &s;
    double p = 0.0;
    for (int k = 0; k < 3; ++k) {
      const std::complex<double> e = std::polar(src->pu * src->base_kv_ll * 1e3 / std::sqrt(3.0),
                                                (src->angle_deg - 120.0 * k) * std::numbers::pi / 180.0);
      const std::complex<double> v = c.phasor.at(src->terminal.bus, k + 1).v_volt;
      p += (e * std::conj((e - v) / src->z_ohm(k, k))).real();
    }
    out.push_back(p);
  }
  return out;
}

// Average power of each stub over `steps` steps.
std::vector<double> emt_stub_power_w(const AssembledCircuit& c, const NmgLayout& layout, emt::Simulation& sim,
                                     int steps) {
  const std::vector<InverterSlot> slots = inverter_slots(c, layout);
  std::vector<double> p(slots.size(), 0.0);
  for (int k = 0; k < steps; ++k) {
    sim.step();
    for (std::size_t s = 0; s < slots.size(); ++s)
      p[s] += slots[s].stub->current_a().dot(slots[s].stub->voltage_v()) / steps;
  }
  return p;
}

void expect_every_microgrid_energized(const NmgCase& c, const std::vector<std::complex<double>>& v) {
  for (const Microgrid& mg : c.nmg.layout.microgrids) {
    double worst_pu = 0.0;
    std::string where;
    for (std::size_t n = 0; n < c.circuit.description.nodes().size(); ++n) {
      const NodeSpec& node = c.circuit.description.nodes()[n];
      if (c.nmg.layout.microgrid_of_bus(node.bus) != &mg) continue;
      const double off_pu = std::abs(std::abs(v[n]) / (std::numbers::sqrt2 * node.base_ln_v) - 1.0);
      if (off_pu > worst_pu) {
        worst_pu = off_pu;
        where = node.name();
      }
    }
    report(mg.name + " largest deviation from nominal voltage, pu", worst_pu, kEnergizedBand_pu, where);
    EXPECT_LT(worst_pu, kEnergizedBand_pu) << mg.name << " at " << where;
  }
}

TEST(IslandedNmg, EveryMicrogridIsEnergizedByItsOwnSourceAndMatchesThePhasorSolution) {
  NmgCase c = nmg_case(false);
  const std::vector<std::complex<double>> want = steady_state_phasors(c.circuit.description, c.phasor);
  emt::Simulation sim(std::move(c.circuit.circuit), {.step_s = kStep_s});
  sim.initialize_from_phasors(want, 60.0);
  const std::vector<std::complex<double>> got = run_and_take_phasors(sim, kThreeCycles);

  const Deviation d = worst_deviation(c.circuit.description, got, want);
  report("islanded NMG, EMT vs phasor, worst node-phase (" + std::to_string(d.nodes) + ")", d.worst, kPhasorTolerance,
         d.where);
  EXPECT_LT(d.worst, kPhasorTolerance) << d.where;
  expect_every_microgrid_energized(c, got);

  // With the breakers open each stub feeds its own microgrid only: its power matches the
  // phasor solver's, and is within the microgrid's load +- 10 % (constant Z off nominal, losses).
  const std::vector<double> emt_w = emt_stub_power_w(c.circuit, c.nmg.layout, sim, kThreeCycles);
  const std::vector<double> phasor_w = phasor_stub_power_w(c);
  for (std::size_t k = 0; k < emt_w.size(); ++k) {
    std::cout << "[ measured ] " << c.nmg.layout.microgrids[k].name << " stub " << emt_w[k] / 1e3 << " kW (phasor "
              << phasor_w[k] / 1e3 << " kW)\n";
    EXPECT_NEAR(emt_w[k], phasor_w[k], 1e-3 * phasor_w[k]);
  }
}

TEST(IslandedNmg, WithEveryBreakerClosedTheSevenSourcesShareTheNetwork) {
  NmgCase open = nmg_case(false);
  const NmgCase closed = nmg_case(true);
  emt::Simulation sim(std::move(open.circuit.circuit), {.step_s = kStep_s});
  sim.initialize_from_phasors(steady_state_phasors(open.circuit.description, open.phasor), 60.0);
  for (int k = 0; k < 100; ++k) sim.step();
  for (const InterMgBreaker& b : open.nmg.layout.breakers) sim.set_switch(open.circuit.switch_named(b.switch_line), true);
  // The closing transient decays with the network's L/R (tens of ms): 0.5 s is 20 time constants.
  for (int k = 0; k < 25000; ++k) sim.step();

  const std::vector<std::complex<double>> want = steady_state_phasors(closed.circuit.description, closed.phasor);
  const std::vector<std::complex<double>> got = run_and_take_phasors(sim, kThreeCycles);
  const Deviation d = worst_deviation(open.circuit.description, got, want);
  report("NMG after closing the six breakers, EMT vs phasor of the closed network", d.worst, kPhasorTolerance, d.where);
  EXPECT_LT(d.worst, kPhasorTolerance) << d.where;
  EXPECT_EQ(sim.stats().refactorizations, 1);  // six breakers in one step: one refactor

  const std::vector<double> emt_w = emt_stub_power_w(open.circuit, open.nmg.layout, sim, kThreeCycles);
  const std::vector<double> phasor_w = phasor_stub_power_w(closed);
  double total_w = 0.0;
  for (std::size_t k = 0; k < emt_w.size(); ++k) {
    std::cout << "[ measured ] closed: " << open.nmg.layout.microgrids[k].name << " stub " << emt_w[k] / 1e3
              << " kW (phasor " << phasor_w[k] / 1e3 << " kW)\n";
    EXPECT_NEAR(emt_w[k], phasor_w[k], 1e-3 * std::abs(phasor_w[k]));
    EXPECT_GT(emt_w[k], 0.0);  // every source takes part
    total_w += emt_w[k];
  }
  // Power flows across the breakers: the shares differ from the islanded loads.
  const std::vector<double> islanded_w = phasor_stub_power_w(open);
  double moved_w = 0.0;
  for (std::size_t k = 0; k < emt_w.size(); ++k) moved_w += std::abs(emt_w[k] - islanded_w[k]);
  EXPECT_GT(moved_w, 0.01 * total_w);
}

}  // namespace
}  // namespace nmg::feeder::test
