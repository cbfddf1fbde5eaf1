// The IEEE 123 short-circuit study against a second method: the power flow of the same network
// with the fault itself as a constant-impedance load. No published fault currents for this
// OpenDSS model were found (docs/faultstudy.md, "Validation"), hence the second method.
#include "nmg/network/opendss_reader.hpp"
#include "nmg/powerflow/fault_csv.hpp"
#include "nmg/powerflow/powerflow.hpp"
#include "nmg/powerflow/short_circuit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <iostream>

namespace nmg::powerflow {
namespace {

using C = std::complex<double>;

const std::filesystem::path kSource(NMG_SOURCE_DIR);

network::Network ieee123() {
  network::Network net = network::read_opendss(kSource / "configs/ieee123/IEEE123Master_IEEElengths.dss");
  network::set_regulator_taps(net, network::ieee123_published_taps());
  return net;
}

// A resistance between two nodes of `bus` (to_node 0 = ground) as a constant-impedance load piece.
network::LoadPhase resistor(int from_node, int to_node, double r_ohm) {
  const double v_rated = 1000.0;  // any: the admittance is P / V^2
  return {from_node, to_node, v_rated * v_rated / r_ohm, 0.0, v_rated};
}

// The fault of `f` as loads: each faulted phase through r to a common point, that point
// grounded (SLG) or floating. Floating three-phase: the star of three r is a delta of 3 r
// (Y-delta transform of equal resistors); floating two-phase: 2 r between the phases.
network::Load fault_as_load(const BusFault& f, double r) {
  network::Load l;
  l.name = "fault";
  l.bus = f.bus;
  l.model = network::LoadModel::constant_impedance;
  switch (f.kind) {
    case FaultKind::line_to_ground: l.pieces = {resistor(f.nodes[0], 0, r)}; break;
    case FaultKind::line_to_line: l.pieces = {resistor(f.nodes[0], f.nodes[1], 2.0 * r)}; break;
    case FaultKind::three_phase:
      l.pieces = {resistor(1, 2, 3.0 * r), resistor(2, 3, 3.0 * r), resistor(3, 1, 3.0 * r)};
      break;
  }
  return l;
}

// Current each faulted phase sends into the fault loads, from the power-flow voltages.
std::vector<C> load_currents(const PowerFlowResult& pf, const network::Load& l) {
  std::vector<int> nodes;
  std::vector<C> current;
  auto v = [&](int node) { return node == 0 ? C{} : pf.at(l.bus, node).v_volt; };
  for (const network::LoadPhase& piece : l.pieces) {
    const C i = (v(piece.from_node) - v(piece.to_node)) * piece.p_w / (piece.v_rated_v * piece.v_rated_v);
    for (auto [node, sign] : {std::pair{piece.from_node, 1.0}, std::pair{piece.to_node, -1.0}}) {
      if (node == 0) continue;
      const auto at = std::find(nodes.begin(), nodes.end(), node);
      if (at == nodes.end()) {
        nodes.push_back(node);
        current.push_back(sign * i);
      } else {
        current[static_cast<std::size_t>(at - nodes.begin())] += sign * i;
      }
    }
  }
  return current;  // in order of first appearance: 1, 2, 3 / the pair / the phase, as BusFault::nodes
}

// Worst relative difference between the study and the power flow over every fault of `r`.
double worst_against_powerflow(const network::Network& sc_net, const ShortCircuitResult& r, double r_fault,
                               const std::vector<std::string>& only = {}) {
  double worst = 0.0;
  std::string where;
  for (const BusFault& f : r.faults) {
    if (!only.empty() && std::find(only.begin(), only.end(), f.bus) == only.end()) continue;
    network::Network net = sc_net;
    net.loads.push_back(fault_as_load(f, r_fault));
    const std::vector<C> i = load_currents(solve(net), net.loads.back());
    EXPECT_EQ(i.size(), f.current_a.size()) << f.bus;
    for (std::size_t k = 0; k < std::min(i.size(), f.current_a.size()); ++k) {
      const double d = std::abs(f.current_a[k] - i[k]) / std::abs(i[k]);
      if (d > worst) {
        worst = d;
        where = f.bus + " " + fault_kind_name(f.kind) + " node " + std::to_string(f.nodes[k]);
      }
    }
  }
  std::cout << "worst relative difference " << worst << " at " << where << "\n";
  return worst;
}

// Both are direct solves of the same linear network (the power flow with only constant-Z loads
// converges in its first iteration); the difference is round-off, amplified by the matrix's
// condition (KLU rcond 4.5e-8: 1e-6 ohm switches beside 0.1 ohm lines). 1e-7 bounds that with
// margin and is far below what any protection study resolves.
constexpr double kRel = 1e-7;

TEST(ShortCircuitIeee123, EveryFaultWithHalfAnOhmMatchesThePowerFlowWithTheFaultAsALoad) {
  const network::Network sc_net = short_circuit_network(ieee123());
  const double r_fault = 0.5;
  const ShortCircuitResult r = short_circuit_study(sc_net, {.r_fault_ohm = r_fault});
  EXPECT_GT(r.buses_studied, 120u);
  EXPECT_LT(worst_against_powerflow(sc_net, r, r_fault), kRel);
}

TEST(ShortCircuitIeee123, NearlyBoltedFaultsMatchThePowerFlowToo) {
  const network::Network sc_net = short_circuit_network(ieee123());
  const double r_fault = 1e-3;
  const ShortCircuitResult r = short_circuit_study(sc_net, {.r_fault_ohm = r_fault});
  EXPECT_LT(worst_against_powerflow(sc_net, r, r_fault, {"150", "13", "60", "76", "97", "11", "26", "114"}), kRel);
}

TEST(ShortCircuitIeee123, FaultCurrentsFallAlongTheMainFeeder) {
  // Bolted 3ph positive-sequence current: every line adds impedance, so it falls bus after bus.
  const ShortCircuitResult r = short_circuit_study(ieee123());
  double previous = INFINITY;
  for (const std::string bus : {"150r", "149", "1", "7", "8", "13", "152", "52", "53", "54", "57", "60"}) {
    const auto f = std::find_if(r.faults.begin(), r.faults.end(), [&](const BusFault& x) {
      return x.bus == bus && x.kind == FaultKind::three_phase;
    });
    ASSERT_NE(f, r.faults.end()) << bus;
    const double i = std::abs(positive_sequence_a(*f));
    EXPECT_LT(i, previous) << bus;
    previous = i;
  }
}

// Bus 13 by hand: 1200 ft of IEEE configuration 1 from the substation (L115, L3, L7, L10),
// with the configuration's impedance matrix as the IEEE 123 document prints it (ohm/mile) and
// its transposed equivalent Z1 = mean(self) - mean(mutual), Z0 = mean(self) + 2 mean(mutual).
// The line is not transposed, so the phases differ by up to 15 %; the transposed equivalent
// should still give the positive-sequence 3ph current and the phase-averaged SLG current to
// about 1 %, so 2 % is asked. Regulators at neutral (the file's taps), loads out.
TEST(ShortCircuitIeee123, Bus13AgreesWithTheTransposedEquivalentOfIeeeConfiguration1) {
  const ShortCircuitResult r =
      short_circuit_study(network::read_opendss(kSource / "configs/ieee123/IEEE123Master_IEEElengths.dss"));
  const C self = (C(0.4576, 1.0780) + C(0.4666, 1.0482) + C(0.4615, 1.0651)) / 3.0;
  const C mutual = (C(0.1560, 0.5017) + C(0.1535, 0.3849) + C(0.1580, 0.4236)) / 3.0;
  const double miles = 1200.0 / 5280.0;
  const C z_source(0.0, 1e-4);  // the master's Vsource; RG1 (3.5e-5 ohm) and Sw1 are far smaller than the line
  const C z1 = z_source + (self - mutual) * miles, z0 = z_source + (self + 2.0 * mutual) * miles;
  const double v = 4160.0 / std::sqrt(3.0);
  double slg_mean = 0.0, three_phase = 0.0;
  for (const BusFault& f : r.faults) {
    if (f.bus != "13") continue;
    if (f.kind == FaultKind::three_phase) three_phase = std::abs(positive_sequence_a(f));
    if (f.kind == FaultKind::line_to_ground) slg_mean += std::abs(f.current_a[0]) / 3.0;
  }
  std::cout << "bus 13: 3ph " << three_phase << " A (hand " << v / std::abs(z1) << "), SLG mean " << slg_mean
            << " A (hand " << 3.0 * v / std::abs(2.0 * z1 + z0) << ")\n";
  EXPECT_NEAR(three_phase, v / std::abs(z1), 0.02 * three_phase);
  EXPECT_NEAR(slg_mean, 3.0 * v / std::abs(2.0 * z1 + z0), 0.02 * slg_mean);
}

// The study keeps the lines' shunt charging (the power flow's line model); the classical
// method leaves it out. On this 4.16 kV feeder of short overhead lines that choice is below
// any engineering resolution: it is checked here, and the number is in docs/faultstudy.md.
TEST(ShortCircuitIeee123, LineChargingMovesNoFaultCurrentByMoreThanATenthOfAPercent) {
  const network::Network net = ieee123();
  network::Network uncharged = net;
  for (network::Line& l : uncharged.lines) l.c_farad.setZero();
  const ShortCircuitResult with = short_circuit_study(net), without = short_circuit_study(uncharged);
  ASSERT_EQ(with.faults.size(), without.faults.size());
  double worst = 0.0;
  for (std::size_t k = 0; k < with.faults.size(); ++k)
    for (std::size_t p = 0; p < with.faults[k].current_a.size(); ++p)
      worst = std::max(worst, std::abs(with.faults[k].current_a[p] - without.faults[k].current_a[p]) /
                                  std::abs(without.faults[k].current_a[p]));
  std::cout << "line charging: worst relative change of a fault current " << worst << "\n";
  EXPECT_LT(worst, 1e-3);
}

}  // namespace
}  // namespace nmg::powerflow
