// EMT step cost of a ~390-node feeder as a ratio to one bare klu_solve of the same
// matrix, and the cost of a breaker event (restamp + klu_refactor + the step across it,
// critically damped or trapezoidal) as a ratio to a normal step, measured in one run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "nmg/emt/klu_solver.hpp"
#include "synthetic_feeder.hpp"
#include "bench_times.h"

namespace nmg::emt::bench {
namespace {

constexpr int kBuses = 130;
constexpr double kStep_s = 20e-6;

void BM_EmtStep(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  for (int k = 0; k < 1000; ++k) f.sim->step();
  for (auto _ : state) {
    f.sim->step();
    benchmark::DoNotOptimize(f.sim->solution().data());
  }
  state.counters["unknowns"] = f.sim->stats().unknowns;
  state.counters["nonzeros"] = static_cast<double>(f.sim->stats().nonzeros);
}

// The same matrix, solved alone: copy of the system, its own KLU factors, and a fixed
// right-hand side restored before each solve (a 3 kB copy, included in the time).
void BM_BareKluSolve(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  for (int k = 0; k < 1000; ++k) f.sim->step();
  SparseSystem system = f.sim->system();
  KluSolver solver(system, 1e-12);
  solver.factor();
  const std::vector<double> b(f.sim->solution().begin(), f.sim->solution().end());
  std::vector<double> x(b.size());
  for (auto _ : state) {
    std::copy(b.begin(), b.end(), x.begin());
    solver.solve_in_place(x);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_BareKluRefactor(benchmark::State& state) {
  SyntheticFeeder f = make_synthetic_feeder(kBuses, kStep_s);
  SparseSystem system = f.sim->system();
  KluSolver solver(system, 1e-12);
  solver.factor();
  for (auto _ : state) solver.refactor();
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
  if (step > 0 && solve > 0) std::printf("EMT step / bare klu_solve = %.2f (goal <= 2)\n", step / solve);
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
