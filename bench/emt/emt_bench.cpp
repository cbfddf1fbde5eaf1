// EMT step cost of a ~390-node feeder as a ratio to one bare klu_solve of the same
// matrix, and the cost of a breaker event (restamp + klu_refactor + the step across it,
// critically damped or trapezoidal) as a ratio to a normal step, measured in one run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "synthetic_feeder.hpp"
#include "bench_times.h"
#include "klu_bench_cases.h"

namespace nmg::emt::bench {
namespace {

constexpr int kBuses = 130;
constexpr double kStep_s = 20e-6;
constexpr double kMinRcond = 1e-12;

void BM_EmtStep(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  nmg::bench::run_emt_steps(state, *f.sim);
}

void BM_BareKluSolve(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  nmg::bench::run_bare_klu_solve(state, *f.sim, kMinRcond);
}

void BM_FixedPatternSolve(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  nmg::bench::run_fixed_pattern_solve(state, *f.sim, kMinRcond);
}

void BM_BareKluRefactor(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  nmg::bench::run_bare_klu_refactor(state, *f.sim, kMinRcond);
}

// One breaker event per iteration (toggle, then the step that applies it).
void BM_BreakerEventAndStep(benchmark::State& state, SwitchingDamping damping) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s, damping);
  Breaker<3>& brk = *f.breakers.front();
  for (auto _ : state) {
    f.sim->set_switch(brk, !brk.closed());
    f.sim->step();
  }
  state.counters["fresh_factorizations"] = static_cast<double>(f.sim->stats().fresh_factorizations);
}

BENCHMARK(BM_EmtStep)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareKluSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FixedPatternSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BareKluRefactor)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BreakerEventAndStep, cda, SwitchingDamping::critical_damping_adjustment)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BreakerEventAndStep, trapezoidal, SwitchingDamping::none)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace nmg::emt::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  nmg::bench::BenchTimes times;
  benchmark::RunSpecifiedBenchmarks(&times);
  const double step = times.time("BM_EmtStep");
  const double solve = times.time("BM_BareKluSolve");
  const double refactor = times.time("BM_BareKluRefactor");
  const double event = times.time("BM_BreakerEventAndStep/cda");
  const double event_trapezoidal = times.time("BM_BreakerEventAndStep/trapezoidal");
  const double fixed = times.time("BM_FixedPatternSolve");
  if (step > 0 && solve > 0) std::printf("EMT step / bare klu_solve = %.2f (goal <= 2)\n", step / solve);
  if (fixed > 0 && solve > 0) std::printf("fixed-pattern solve / bare klu_solve = %.2f\n", fixed / solve);
  if (event > 0 && step > 0) {
    std::printf("switching step with CDA / normal step = %.2f; breaker event cost (event+step - step) = %.2f us, "
                "bare klu_refactor = %.2f us\n",
                event / step, event - step, refactor);
  }
  if (event > 0 && event_trapezoidal > 0) {
    std::printf("switching step trapezoidal / normal step = %.2f; CDA's extra half step = %.2f us\n",
                event_trapezoidal / step, event - event_trapezoidal);
  }
  benchmark::Shutdown();
  return 0;
}
