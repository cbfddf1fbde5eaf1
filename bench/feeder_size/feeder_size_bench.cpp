// EMT step cost against network size (issue 15): IEEE 13, 34, 37 and 123 as their OpenDSS
// files give them (grid-connected through their own Vsource, regulators at the taps the files
// leave, every load constant impedance as the EMT assembly models it), each started in its
// phasor steady state. For each, in one run: the EMT step, one bare klu_solve of the same
// matrix and the step's own fixed-pattern solve, in the thread's CPU time (the time this
// thread ran, so that being descheduled on the shared machine does not count), as medians of
// rounds that alternate between the three (a burst of load hits them alike), printed as one
// table with
// the matrix's size and the factors' entries, then the least-squares line of the step's cost
// against the number of unknowns.
// Usage: nmg_feeder_size_bench [rounds]   (default kDefaultRounds)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/feeder/assembled_circuit.hpp"
#include "nmg/feeder/steady_state.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/powerflow/powerflow.hpp"
#include "cpu_time.h"
#include "klu_bench_cases.h"

namespace nmg::feeder::bench {
namespace {

using nmg::bench::cpu_microseconds_per_call;
using nmg::bench::median_of;

constexpr double kStep_s = 20e-6;  // the plant's averaged-model step (as bench/feeder)
constexpr double kMinRcond = 1e-14;
constexpr int kDefaultRounds = 9;
// Calls timed per round and case: about 10 ms on the smallest feeder, so that the clock's
// resolution and the loop's overhead are negligible (the whole run is about 10 s).
constexpr int kCallsPerRound = 20000;

struct FeederCase {
  const char* name;
  const char* master;  // under configs/
};

constexpr FeederCase kFeeders[] = {
    {"IEEE 13", "ieee13/IEEE13Nodeckt.dss"},
    {"IEEE 34", "ieee34/ieee34Mod1.dss"},
    {"IEEE 37", "ieee37/ieee37.dss"},
    {"IEEE 123", "ieee123/IEEE123Master.dss"},
};

struct Row {
  const char* name;
  int buses = 0, nodes = 0, unknowns = 0;
  std::size_t nonzeros = 0, factor_nonzeros = 0;
  double step_us = 0.0, klu_us = 0.0, fixed_us = 0.0;
};

// The feeder's EMT simulation in the phasor steady state of the same circuit.
std::unique_ptr<emt::Simulation> grid_connected(const network::Network& net, AssembledCircuit& circuit) {
  const powerflow::PowerFlowResult pf =
      powerflow::solve(phasor_equivalent_network(net), {.constant_impedance_loads = true});
  auto sim = std::make_unique<emt::Simulation>(std::move(circuit.circuit), emt::SimulationOptions{.step_s = kStep_s});
  sim->initialize_from_phasors(steady_state_phasors(circuit.description, pf), 60.0);
  return sim;
}

Row measure(const FeederCase& feeder, int rounds) {
  const network::Network net =
      network::read_opendss(std::filesystem::path(NMG_SOURCE_DIR) / "configs" / feeder.master);
  AssembledCircuit circuit = build_emt_circuit(net);
  Row row{.name = feeder.name};
  row.buses = static_cast<int>(net.buses.size());
  std::unique_ptr<emt::Simulation> sim = grid_connected(net, circuit);
  nmg::bench::warm_up(*sim);
  nmg::bench::BareKlu klu(*sim, kMinRcond);
  double sink = 0.0;
  std::vector<double> step_us, klu_us, fixed_us;
  for (int round = 0; round < rounds; ++round) {
    step_us.push_back(cpu_microseconds_per_call([&] { sim->step(); }, kCallsPerRound));
    klu_us.push_back(cpu_microseconds_per_call([&] { sink += klu.solve()[0]; }, kCallsPerRound));
    fixed_us.push_back(cpu_microseconds_per_call([&] { sink += klu.solve_fixed_pattern()[0]; }, kCallsPerRound));
  }
  if (!std::isfinite(sink + sim->solution()[0])) std::printf("(non-finite solution in %s)\n", feeder.name);
  row.nodes = sim->circuit().node_count();
  row.unknowns = sim->stats().unknowns;
  row.nonzeros = sim->stats().nonzeros;
  row.factor_nonzeros = sim->stats().factor_nonzeros;
  row.step_us = median_of(step_us);
  row.klu_us = median_of(klu_us);
  row.fixed_us = median_of(fixed_us);
  return row;
}

// Least-squares line y = a + b x.
struct Line {
  double a = 0.0, b = 0.0;
};

Line fit(const std::vector<double>& x, const std::vector<double>& y) {
  const auto n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sx += x[k];
    sy += y[k];
    sxx += x[k] * x[k];
    sxy += x[k] * y[k];
  }
  const double b = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {(sy - b * sx) / n, b};
}

void print(const std::vector<Row>& rows) {
  std::printf("\n| feeder | buses | EMT nodes | unknowns | matrix nonzeros | factor entries (L+U+F) | EMT step, us | "
              "bare klu_solve, us | fixed-pattern solve, us | step / klu_solve | ns per unknown |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> unknowns, step, solve;
  for (const Row& r : rows) {
    std::printf("| %s | %d | %d | %d | %zu | %zu | %.2f | %.2f | %.2f | %.2f | %.1f |\n", r.name, r.buses, r.nodes,
                r.unknowns, r.nonzeros, r.factor_nonzeros, r.step_us, r.klu_us, r.fixed_us, r.step_us / r.klu_us,
                r.step_us * 1e3 / r.unknowns);
    unknowns.push_back(r.unknowns);
    step.push_back(r.step_us);
    solve.push_back(r.klu_us);
  }
  const Line s = fit(unknowns, step), k = fit(unknowns, solve);
  std::printf("\nleast squares over the %zu feeders: EMT step = %.3f us + %.2f ns x unknowns; bare klu_solve = "
              "%.3f us + %.2f ns x unknowns\n",
              rows.size(), s.a, s.b * 1e3, k.a, k.b * 1e3);
}

}  // namespace
}  // namespace nmg::feeder::bench

int main(int argc, char** argv) {
  using namespace nmg::feeder::bench;
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : kDefaultRounds;
  std::vector<Row> rows;
  for (const FeederCase& f : kFeeders) rows.push_back(measure(f, rounds));
  print(rows);
  return 0;
}
