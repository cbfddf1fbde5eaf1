#pragma once
// The life of every EMT component (the DPsim split): the solver owns the matrix and
// never knows what a component is.
//   prepare(ctx)            once, with the step size and the first extra unknown;
//   stamp_matrix(m)         at finalize and whenever the component asked for a restamp;
//   stamp_sources(rhs, t)   every step, before the solve: source values at the end t of
//                           the step (only components with has_sources());
//   update(x)               every step, after the solve: new currents and history;
//   stamp_history(rhs)      the history currents of the present state, for the next step;
//   set_next_step_rule(r)   across a switching event: recomputes the history of the
//                           present state for a step by rule r (integration_rule.hpp).
// The simulation calls update and stamp_history back to back through advance(), one
// virtual call per component and step while the component is hot in cache; derive
// from ComponentImpl<Self> to get it. Nothing on these paths may allocate, lock or log.

#include <cstddef>
#include <string>
#include <vector>

#include "nmg/emt/integration_rule.hpp"
#include "nmg/emt/phasor.hpp"
#include "nmg/emt/stamp.hpp"

namespace nmg::emt {

class RestampQueue;

/// Why a component asks for a restamp: a topology change (a switch) is a discontinuity
/// that critical damping adjustment steps across; a parameter change (a tap) is not.
enum class RestampCause { parameter_change, topology_change };

struct PrepareContext {
  double step_s;
  /// Index of this component's first extra unknown (only meaningful if it has any).
  UnknownIndex first_extra_unknown;
};

class Component {
 public:
  explicit Component(std::string name);
  virtual ~Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;

  const std::string& name() const { return name_; }

  /// Extra MNA unknowns (e.g. the currents of ideal voltage sources).
  virtual int extra_unknown_count() const { return 0; }
  /// Called once when the simulation is built; computes the companion models.
  virtual void prepare(const PrepareContext& ctx) = 0;
  /// Adds the matrix contributions. Must stamp the same positions, in the same order,
  /// every time it is called (the sparse pattern never changes).
  virtual void stamp_matrix(MatrixStamper& m) const = 0;
  /// True if stamp_sources adds anything (sources set from outside or by a waveform).
  virtual bool has_sources() const { return false; }
  /// Adds the source terms for the step that ends at t_next_s.
  virtual void stamp_sources(RhsView /*rhs*/, double /*t_next_s*/) const {}
  /// Adds the history currents of the present state (used by the next step).
  virtual void stamp_history(RhsView rhs) const = 0;
  /// Recomputes the history terms (and whatever else the rule changes) of the present
  /// state (v, i) for a next step by `rule`; update() uses the same ones and leaves
  /// those of a trapezoidal step. From the state alone, so the rule can change at any
  /// step in either direction; an element without storage does nothing.
  virtual void set_next_step_rule(IntegrationRule rule) = 0;
  /// Reads the new solution, updates the currents and the next history terms.
  virtual void update(SolutionView x) = 0;
  /// update(x), then stamp_history(next_history).
  virtual void advance(SolutionView x, RhsView next_history) = 0;
  /// Sets the state (inductor currents, capacitor voltages) to the sinusoidal steady
  /// state given by the node voltage phasors at t = 0.
  virtual void initialize_from_phasors(const PhasorView& v, double omega_rad_s) = 0;
  /// Sets the state to zero (all currents and capacitor voltages 0).
  virtual void reset_state() = 0;

  /// Used by Simulation: where restamp requests go, and the component's position.
  void attach(RestampQueue* queue, std::size_t index) {
    queue_ = queue;
    index_ = index;
  }
  std::size_t simulation_index() const { return index_; }

 protected:
  /// Asks the simulation to restamp this component and refactor before the next step
  /// (breaker state, tap). Without a simulation the next build uses the new values anyway.
  void request_restamp(RestampCause cause);

 private:
  friend class RestampQueue;
  std::string name_;
  RestampQueue* queue_ = nullptr;
  std::size_t index_ = 0;
  bool restamp_pending_ = false;
};

/// Implements advance() with the derived class's own update and stamp_history, called
/// non-virtually so that they inline.
template <class Derived, class Base = Component>
class ComponentImpl : public Base {
 public:
  using Base::Base;
  void advance(SolutionView x, RhsView next_history) final {
    auto& self = static_cast<Derived&>(*this);
    self.Derived::update(x);
    self.Derived::stamp_history(next_history);
  }
};

/// Preallocated list of components waiting for a restamp, applied at the start of the
/// next step with one numeric refactorization.
class RestampQueue {
 public:
  void reserve(std::size_t capacity);
  void push(Component& c, RestampCause cause);
  bool empty() const { return size_ == 0; }
  /// True if a queued request is a topology change (cleared by drain).
  bool holds_topology_change() const { return topology_change_; }
  /// Calls f(component) for each queued component, then empties the queue.
  template <class F>
  void drain(F&& f) {
    for (std::size_t i = 0; i < size_; ++i) {
      items_[i]->restamp_pending_ = false;
      f(*items_[i]);
    }
    size_ = 0;
    topology_change_ = false;
  }

 private:
  std::vector<Component*> items_;
  std::size_t size_ = 0;
  bool topology_change_ = false;
};

}  // namespace nmg::emt
