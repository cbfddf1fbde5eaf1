#pragma once
// Runs a circuit: the constructor finalizes it (extra unknowns, companion models,
// sparse pattern, klu_analyze, klu_factor, condition check); step() advances one
// trapezoidal step. Time is kept as an integer step count.
//
// Per step, without allocation, locking or logging:
//   1. pending restamps (breaker events, taps): rewrite those components' matrix
//      values and klu_refactor once (klu_factor afresh if the old pivot order went bad);
//   2. rhs = the history currents gathered in the previous step, plus the source terms
//      at t_{n+1} of the few components that have sources;
//   3. klu_solve in place; a NaN or infinity throws NonFiniteSolutionError;
//   4. every component updates its currents and stamps its next history (advance()).
// The step across a switch event is, by default, two backward-Euler half steps
// (critical damping adjustment, SwitchingDamping), on the same matrix.

#include <complex>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "nmg/emt/circuit.hpp"
#include "nmg/emt/klu_solver.hpp"
#include "nmg/emt/sparse_system.hpp"

namespace nmg::emt {

class Switch;

/// What the step across a topology change (a breaker or switch operation) does.
enum class SwitchingDamping {
  /// Critical damping adjustment (Marti & Lin, IEEE Trans. Power Systems 4(2), 1989;
  /// Lin & Marti, 1990): that step is two backward-Euler half steps h/2, whose damping
  /// removes the trapezoidal rule's step-to-step oscillation after closing onto a
  /// capacitance or chopping an inductor current; trapezoidal again from the next step.
  /// Same matrix (integration_rule.hpp), so no extra factorization: about one more
  /// solve and one more pass over the components per event.
  critical_damping_adjustment,
  /// Trapezoidal throughout: the event is integrated as a ramp over its step and rings.
  none,
};

struct SimulationOptions {
  double step_s = 20e-6;
  /// Below this klu_rcond the matrix counts as ill-conditioned (keeps >= ~6 digits).
  double min_rcond = 1e-10;
  SwitchingDamping switching_damping = SwitchingDamping::critical_damping_adjustment;
  /// A refactorization keeps the pivot order of the last fresh factorization; if its
  /// klu_rcond falls below this fraction of that factorization's (or below min_rcond),
  /// the pivot order has gone bad for the new values and the matrix is factored afresh.
  /// Not 1e-3: closing a 1 mOhm breaker alone lowers rcond by ~2e-4 (its 1e3 S joins
  /// the pivots), whatever the pivot order; a bad order loses many more orders.
  double fresh_factorization_rcond_ratio = 1e-6;
};

struct SolverStats {
  std::int64_t refactorizations = 0;
  /// Refactorizations redone with new pivoting (fresh_factorization_rcond_ratio).
  std::int64_t fresh_factorizations = 0;
  /// Steps taken as two backward-Euler half steps (SwitchingDamping).
  std::int64_t critically_damped_steps = 0;
  double rcond = 0.0;           ///< klu_rcond of the current factors
  double condition_1norm = 0.0; ///< klu_condest at finalize
  int unknowns = 0;
  std::size_t nonzeros = 0;
  std::size_t factor_nonzeros = 0;  ///< entries of the current L, U and F (KluSolver::factor_nonzeros)
};

class Simulation {
 public:
  Simulation(Circuit circuit, SimulationOptions options);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// All states zero at t = 0 (the default after construction).
  void initialize_zero_state();
  /// Sinusoidal steady state at t = 0 from node voltage phasors (peak volts, one per
  /// node, x(t) = Re(X exp(j omega t))), e.g. the power-flow solution.
  void initialize_from_phasors(std::span<const std::complex<double>> node_voltage_v, double frequency_hz);

  void step();
  /// Breaker operation; applied at the start of the next step.
  void set_switch(Switch& sw, bool closed);

  std::int64_t step_index() const { return step_index_; }
  double time_s() const { return static_cast<double>(step_index_) * options_.step_s; }
  double step_s() const { return options_.step_s; }
  double node_voltage_v(NodeIndex n) const { return SolutionView(buffer_.data())[n]; }
  /// Node voltages then extra unknowns after the last step.
  std::span<const double> solution() const { return {buffer_.data() + 1, buffer_.size() - 1}; }
  const Circuit& circuit() const { return circuit_; }
  const SparseSystem& system() const { return system_; }
  const SolverStats& stats() const { return stats_; }
  /// Name of an unknown for messages: a node name, or "current k of <source>".
  std::string unknown_name(UnknownIndex u) const;

 private:
  void apply_restamps();
  void rebuild_history(IntegrationRule rule);
  void solve_and_advance(double t_end_s);
  void step_critically_damped();
  void check_finite(double t_end_s) const;
  void factor_checked(bool first);

  Circuit circuit_;
  SimulationOptions options_;
  std::vector<Component*> components_;
  std::vector<const Component*> sources_;
  std::vector<std::size_t> stamp_begin_;   // per component, into the contributions
  std::vector<UnknownIndex> extra_begin_;  // per component
  int unknowns_ = 0;
  SparseSystem system_;
  std::unique_ptr<KluSolver> solver_;
  RestampQueue restamps_;
  std::vector<double> buffer_;   // slot 0: ground, then the unknowns; rhs and solution
  std::vector<double> history_;  // same layout: history currents for the next step
  std::int64_t step_index_ = 0;
  double pivoting_rcond_ = 0.0;  // klu_rcond of the last fresh factorization
  SolverStats stats_;
};

}  // namespace nmg::emt
