#pragma once
// Electrical shorts in the EMT plant (docs/faults.md, "Electrical faults"): each faulted
// phase of a bus through r_ohm to a fault point of its own, and the fault point through
// r_ground_ohm to ground when the fault is grounded. Every path is a one-pole breaker, so,
// as for the tie breakers, the matrix pattern holds them from the start and applying or
// clearing a short is one numeric refactorization, with no allocation.
//
// On-demand shorts (`nmg fault DIR short`) need their paths in the matrix too, so the
// scenario declares their buses beforehand (`fault_points`): each gets a fault point with an
// open path from every phase the bus has and one to ground, and a request chooses which of
// them close and through which resistances.
//
//   ShortCircuits shorts(circuit, config.shorts, config.fault_points, step_ns);  // before the Simulation
//   shorts.apply_due(simulation);                                               // before every step
//   shorts.start_on_demand(point, request);     // between steps; short index shorts.size() + point

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "nmg/emt/breaker.hpp"
#include "nmg/feeder/assembled_circuit.hpp"

namespace nmg::emt {
class Simulation;
}

namespace nmg::emt_plant {

// Below the breaker's closed resistance a fault path would only worsen the matrix's
// conditioning: a bolted fault (r = 0) is this resistance (emt::BreakerParameters).
inline constexpr double kBoltedFaultOhm = 1e-3;

struct ShortCircuit {
  std::string bus;               // the feeder's name, lower case
  std::array<bool, 3> phases{};  // a, b, c
  bool grounded = false;
  double r_ohm = 0.0;         // each phase to the fault point; 0: bolted
  double r_ground_ohm = 0.0;  // fault point to ground, when grounded; 0: bolted
  std::int64_t on_ns = 0;     // applied at the first EMT step at or after it
  std::int64_t off_ns = 0;    // cleared at the first EMT step at or after it
};

// A short that does not fit the feeder (unknown bus, a phase the bus lacks, a bad window);
// index is its place in EmtPlantConfig::shorts.
class ShortCircuitError : public std::invalid_argument {
 public:
  ShortCircuitError(std::size_t short_index, const std::string& what)
      : std::invalid_argument(what), index(short_index) {}
  std::size_t index;
};

// A declared fault point that does not fit the feeder; index is its place in fault_points.
class FaultPointError : public std::invalid_argument {
 public:
  FaultPointError(std::size_t point_index, const std::string& what)
      : std::invalid_argument(what), index(point_index) {}
  std::size_t index;
};

class ShortCircuits {
 public:
  ShortCircuits() = default;  // none
  // Adds every short's fault point and paths (open) to the circuit, then one fault point per
  // declared bus (fault_points, lower case). Throws ShortCircuitError, FaultPointError.
  ShortCircuits(feeder::AssembledCircuit& circuit, const std::vector<ShortCircuit>& shorts,
                const std::vector<std::string>& fault_points, std::int64_t step_ns);

  // Closes or opens the shorts whose time has come; call before each step.
  void apply_due(emt::Simulation& simulation);
  // An on-demand short at fault point `point`: request's phases, resistances and window
  // (its bus is the point's). Returns the problem (a phase the bus lacks, the point still
  // busy) and starts nothing, or "" once scheduled. Allocates nothing.
  std::string start_on_demand(std::size_t point, const ShortCircuit& request);
  std::size_t scheduled_count() const { return scheduled_; }
  // Phase currents into short k's fault point after the last step, A; 0 for a phase it lacks.
  std::array<double, 3> current_a(std::size_t k) const;
  bool active(std::size_t k) const;
  bool faulted(std::size_t k, std::size_t phase) const { return paths_.at(k).used.at(phase); }
  // Scheduled shorts, then fault points.
  std::size_t size() const { return paths_.size(); }

 private:
  struct Paths {
    std::array<emt::Breaker<1>*, 3> phase{};  // null for a phase the short (or the point's bus) lacks
    emt::Breaker<1>* ground = nullptr;
    std::array<bool, 3> used{};  // the phases it faults (a fault point: the last request's)
    bool ground_used = false;
  };
  struct OnDemand {
    std::int64_t on_step = -1, off_step = -1;  // -1: nothing pending
  };
  void set_paths(emt::Simulation& simulation, Paths& p, bool close);
  struct Switching {
    std::int64_t step = 0;
    std::size_t index = 0;
    bool close = false;
  };
  std::vector<Paths> paths_;
  std::vector<Switching> switchings_;  // by step
  std::size_t next_ = 0;
  std::size_t scheduled_ = 0;
  std::vector<OnDemand> on_demand_;  // per fault point
  std::int64_t step_ns_ = 1;

};

}  // namespace nmg::emt_plant
