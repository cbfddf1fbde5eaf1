#pragma once
// Electrical shorts in the EMT plant (docs/faults.md, "Electrical faults"): each faulted
// phase of a bus through r_ohm to a fault point of its own, and the fault point through
// r_ground_ohm to ground when the fault is grounded. Every path is a one-pole breaker, so,
// as for the tie breakers, the matrix pattern holds them from the start and applying or
// clearing a short is one numeric refactorization, with no allocation.
//
//   ShortCircuits shorts(circuit, config.shorts, step_ns);  // before the Simulation exists
//   shorts.apply_due(simulation);                           // before every step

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

class ShortCircuits {
 public:
  ShortCircuits() = default;  // none
  // Adds every short's fault point and paths (open) to the circuit. Throws ShortCircuitError.
  ShortCircuits(feeder::AssembledCircuit& circuit, const std::vector<ShortCircuit>& shorts, std::int64_t step_ns);

  // Closes or opens the shorts whose time has come; call before each step.
  void apply_due(emt::Simulation& simulation);
  // Phase currents into short k's fault point after the last step, A; 0 for a phase it lacks.
  std::array<double, 3> current_a(std::size_t k) const;
  bool active(std::size_t k) const;
  bool faulted(std::size_t k, std::size_t phase) const { return paths_.at(k).phase.at(phase) != nullptr; }
  std::size_t size() const { return paths_.size(); }

 private:
  struct Paths {
    std::array<emt::Breaker<1>*, 3> phase{};  // null for a phase not faulted
    emt::Breaker<1>* ground = nullptr;
  };
  struct Switching {
    std::int64_t step = 0;
    std::size_t index = 0;
    bool close = false;
  };
  std::vector<Paths> paths_;
  std::vector<Switching> switchings_;  // by step
  std::size_t next_ = 0;
};

}  // namespace nmg::emt_plant
