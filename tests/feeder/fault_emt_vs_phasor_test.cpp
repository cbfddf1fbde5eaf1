// Issue 13's check of the EMT's faults against an independent method: the phasor
// short-circuit study (libs/powerflow short_circuit.hpp) of the same grid-connected IEEE 123
// feeder without loads, as short-circuit studies take it. The EMT starts in the no-load
// steady state, a short closes at a bus, and once its DC offset has decayed (the feeder's
// X/R gives tau of a few ms; 0.2 s is over 40 of them) the fundamental of the fault current
// over three cycles must be the study's within 1 %.
#include <gtest/gtest.h>

#include <cmath>

#include "feeder_test_support.hpp"
#include "nmg/emt/phasor.hpp"
#include "nmg/emt_plant/short_circuit.hpp"
#include "nmg/feeder/assembled_circuit.hpp"
#include "nmg/feeder/describe_network.hpp"
#include "nmg/feeder/steady_state.hpp"
#include "nmg/powerflow/short_circuit.hpp"

namespace nmg::feeder::test {
namespace {

constexpr double kRFaultOhm = 0.5;  // each faulted phase to the fault point, both methods
constexpr double kTolerance = 0.01;

const powerflow::BusFault& study_fault(const powerflow::ShortCircuitResult& r, const std::string& bus,
                                       powerflow::FaultKind kind, std::vector<int> nodes) {
  for (const powerflow::BusFault& f : r.faults)
    if (f.bus == bus && f.kind == kind && f.nodes == nodes) return f;
  throw std::runtime_error("no such fault in the study at bus " + bus);
}

// The EMT's fault current phasors (peak) of each faulted phase over three cycles, from 0.2 s
// after the short closes.
std::vector<std::complex<double>> emt_fault_phasors(const network::Network& no_load, emt_plant::ShortCircuit s) {
  const AssemblyOptions options;
  AssembledCircuit c = build_emt_circuit(no_load, options);
  const powerflow::PowerFlowResult prefault = powerflow::solve(phasor_equivalent_network(no_load, options));
  std::vector<std::complex<double>> init = steady_state_phasors(c.description, prefault);
  const auto step_ns = static_cast<std::int64_t>(std::llround(kStep_s * 1e9));
  s.on_ns = step_ns;
  s.off_ns = 1'000'000'000;
  emt_plant::ShortCircuits shorts(c, {s}, {}, step_ns);
  init.resize(static_cast<std::size_t>(c.circuit.node_count()), 0.0);  // the fault point: 0 V through 1 MOhm
  emt::Simulation sim(std::move(c.circuit), {.step_s = kStep_s});
  sim.initialize_from_phasors(init, 60.0);
  const int settle = static_cast<int>(std::lround(0.2 / kStep_s));
  std::vector<std::vector<double>> samples(3);
  double t0_s = 0.0;
  for (int k = 0; k < settle + kThreeCycles; ++k) {
    shorts.apply_due(sim);
    sim.step();
    if (k == settle) t0_s = sim.time_s();
    if (k < settle) continue;
    const std::array<double, 3> i = shorts.current_a(0);
    for (std::size_t p = 0; p < 3; ++p) samples[p].push_back(i[p]);
  }
  std::vector<std::complex<double>> out;
  for (std::size_t p = 0; p < 3; ++p)
    if (s.phases[p]) out.push_back(emt::fundamental_phasor(samples[p], t0_s, kStep_s, 60.0));
  return out;
}

TEST(FaultEmtVsPhasor, SymmetricalFaultCurrentAtThreeBusesIsTheShortCircuitStudys) {
  const network::Network no_load = powerflow::short_circuit_network(ieee123_at_published_taps());
  // The study sees the EMT's circuit (1 mOhm closed switches), with the same fault resistance.
  const powerflow::ShortCircuitResult study =
      powerflow::short_circuit_study(phasor_equivalent_network(no_load), {.r_fault_ohm = kRFaultOhm});
  using powerflow::FaultKind;
  struct Case {
    std::string bus;
    FaultKind kind;
    std::vector<int> nodes;
    emt_plant::ShortCircuit emt;
  };
  // SLG: the EMT's fault point goes to ground through its bolted 1 mOhm, so the phase path
  // takes 1 mOhm less. Three-phase and LL: the fault point floats, as in the study.
  const std::vector<Case> cases = {
      {"13", FaultKind::three_phase, {1, 2, 3}, {.bus = "13", .phases = {true, true, true}, .r_ohm = kRFaultOhm}},
      {"60", FaultKind::line_to_ground, {1}, {.bus = "60", .phases = {true, false, false}, .grounded = true,
                                              .r_ohm = kRFaultOhm - emt_plant::kBoltedFaultOhm}},
      {"76", FaultKind::line_to_line, {2, 3}, {.bus = "76", .phases = {false, true, true}, .r_ohm = kRFaultOhm}},
  };
  for (const Case& c : cases) {
    const powerflow::BusFault& want = study_fault(study, c.bus, c.kind, c.nodes);
    const std::vector<std::complex<double>> got = emt_fault_phasors(no_load, c.emt);
    ASSERT_EQ(got.size(), want.current_a.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      // The study's currents are RMS phasors; the EMT's fundamental is peak.
      const std::complex<double> want_peak = want.current_a[k] * std::sqrt(2.0);
      const double error = std::abs(got[k] - want_peak) / std::abs(want_peak);
      report("bus " + c.bus + " node " + std::to_string(c.nodes[k]) + ": EMT " + std::to_string(std::abs(got[k]) / std::sqrt(2.0)) +
                 " A rms vs study " + std::to_string(std::abs(want.current_a[k])) + " A, relative error",
             error, kTolerance);
      EXPECT_LT(error, kTolerance) << "bus " << c.bus;
    }
  }
}

}  // namespace
}  // namespace nmg::feeder::test
