#pragma once
// The KLU cases the EMT step benchmarks share (bench/emt, bench/feeder, bench/emt_plant): the
// step of a warmed-up simulation, and the same matrix solved or refactored alone. A bare solve
// uses a copy of the system with its own KLU factors and a fixed right-hand side restored
// before each solve (a copy of a few kB, included in the time).
#include <algorithm>
#include <vector>

#include <benchmark/benchmark.h>

#include "nmg/emt/klu_solver.hpp"
#include "nmg/emt/simulation.hpp"

namespace nmg::bench {

inline constexpr int kWarmupSteps = 1000;

inline void warm_up(emt::Simulation& sim) {
  for (int k = 0; k < kWarmupSteps; ++k) sim.step();
}

// One EMT step per iteration, after kWarmupSteps; the matrix's size as counters.
inline void run_emt_steps(benchmark::State& state, emt::Simulation& sim) {
  warm_up(sim);
  for (auto _ : state) {
    sim.step();
    benchmark::DoNotOptimize(sim.solution().data());
  }
  state.counters["unknowns"] = sim.stats().unknowns;
  state.counters["nonzeros"] = static_cast<double>(sim.stats().nonzeros);
}

// The simulation's matrix alone, factored once, and the solution as the fixed right-hand side.
class BareKlu {
 public:
  BareKlu(const emt::Simulation& sim, double min_rcond)
      : system_(sim.system()), solver_(system_, min_rcond), b_(sim.solution().begin(), sim.solution().end()),
        x_(b_.size()) {
    solver_.factor();
  }
  // Restores the right-hand side and solves in place with klu_solve; returns the solution.
  const std::vector<double>& solve() {
    std::copy(b_.begin(), b_.end(), x_.begin());
    solver_.klu_solve_in_place(x_);
    return x_;
  }
  // The same with the solve specialised to the factors' pattern (the one the EMT step uses).
  const std::vector<double>& solve_fixed_pattern() {
    std::copy(b_.begin(), b_.end(), x_.begin());
    solver_.solve_in_place(x_);
    return x_;
  }
  void refactor() { solver_.refactor(); }

 private:
  emt::SparseSystem system_;
  emt::KluSolver solver_;
  std::vector<double> b_, x_;
};

// One bare klu_solve per iteration, after kWarmupSteps of the simulation.
inline void run_bare_klu_solve(benchmark::State& state, emt::Simulation& sim, double min_rcond) {
  warm_up(sim);
  BareKlu klu(sim, min_rcond);
  for (auto _ : state) benchmark::DoNotOptimize(klu.solve().data());
}

// The same solve specialised to the fixed pattern (nmg/sparse/fixed_pattern_lu.hpp).
inline void run_fixed_pattern_solve(benchmark::State& state, emt::Simulation& sim, double min_rcond) {
  warm_up(sim);
  BareKlu klu(sim, min_rcond);
  for (auto _ : state) benchmark::DoNotOptimize(klu.solve_fixed_pattern().data());
}

// One bare klu_refactor per iteration, of the simulation's matrix as built (no warm-up).
inline void run_bare_klu_refactor(benchmark::State& state, const emt::Simulation& sim, double min_rcond) {
  BareKlu klu(sim, min_rcond);
  for (auto _ : state) klu.refactor();
}

}  // namespace nmg::bench
