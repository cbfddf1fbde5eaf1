// EMT step cost of the full islanded 7-microgrid IEEE 123 network (one stub source per
// microgrid) as a ratio to one bare klu_solve of the same matrix, and the cost of a breaker
// event (restamp + klu_refactor + history rebuild), measured in one run.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/feeder/assembled_circuit.hpp"
#include "nmg/feeder/nmg_network.hpp"
#include "nmg/feeder/steady_state.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/powerflow/powerflow.hpp"
#include "nmg/scenario/layout_loader.h"
#include "bench_times.h"
#include "klu_bench_cases.h"

namespace nmg::feeder::bench {
namespace {

constexpr double kStep_s = 20e-6;  // the plant's averaged-model step
constexpr double kMinRcond = 1e-14;

struct NmgRun {
  AssembledCircuit circuit;  // handles into the simulation's components
  std::unique_ptr<emt::Simulation> sim;
};

// Islanded NMG at the published taps, started in its phasor steady state.
NmgRun islanded_nmg() {
  network::Network feeder =
      network::read_opendss(std::filesystem::path(NMG_SOURCE_DIR) / "configs/ieee123/IEEE123Master_IEEElengths.dss");
  network::set_regulator_taps(feeder, network::ieee123_published_taps());
  const NmgNetwork nmg = build_nmg_network(
      std::move(feeder), load_nmg_layout(std::string(NMG_SOURCE_DIR) + "/configs/ieee123/nmg7_layout.yaml"));
  NmgRun run{build_emt_circuit(nmg.network), nullptr};
  const powerflow::PowerFlowResult pf =
      powerflow::solve(phasor_equivalent_network(nmg.network), {.constant_impedance_loads = true});
  run.sim = std::make_unique<emt::Simulation>(std::move(run.circuit.circuit), emt::SimulationOptions{.step_s = kStep_s});
  run.sim->initialize_from_phasors(steady_state_phasors(run.circuit.description, pf), 60.0);
  return run;
}

void BM_NmgEmtStep(benchmark::State& state) {
  NmgRun run = islanded_nmg();
  nmg::bench::run_emt_steps(state, *run.sim);
}

void BM_BareKluSolve(benchmark::State& state) {
  NmgRun run = islanded_nmg();
  nmg::bench::run_bare_klu_solve(state, *run.sim, kMinRcond);
}

void BM_BareKluRefactor(benchmark::State& state) {
  NmgRun run = islanded_nmg();
  nmg::bench::run_bare_klu_refactor(state, *run.sim, kMinRcond);
}

// One breaker event per iteration (toggle 13-18, then the step that applies it).
void BM_BreakerEventAndStep(benchmark::State& state) {
  NmgRun run = islanded_nmg();
  emt::Switch& brk = run.circuit.switch_named("br13-18");
  for (auto _ : state) {
    run.sim->set_switch(brk, !brk.closed());
    run.sim->step();
  }
}

BENCHMARK(BM_NmgEmtStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareKluSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareKluRefactor)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BreakerEventAndStep)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nmg::feeder::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  nmg::bench::BenchTimes times;
  benchmark::RunSpecifiedBenchmarks(&times);
  const double step = times.time("BM_NmgEmtStep"), solve = times.time("BM_BareKluSolve");
  const double refactor = times.time("BM_BareKluRefactor"), event = times.time("BM_BreakerEventAndStep");
  if (step > 0 && solve > 0) std::printf("7-MG NMG: EMT step / bare klu_solve = %.2f (goal <= 2)\n", step / solve);
  if (event > 0 && step > 0) {
    std::printf("breaker event cost (event+step - step) = %.2f us, bare klu_refactor = %.2f us\n", event - step, refactor);
  }
  benchmark::Shutdown();
  return 0;
}
