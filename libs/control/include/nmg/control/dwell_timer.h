#pragma once
// How long a condition has held without interruption, in integer time: the
// sync flag rises only once its conditions have held for the dwell time, so
// that a transient pass (a zero crossing of the frequency error) cannot close
// a breaker.
#include "nmg/control/units.h"

namespace nmg::control {

struct DwellState {
  bool holding = false;   // the condition was true at the last evaluation
  Nanoseconds held_ns = 0;  // time since it became true (0 at the first true sample)
};

// elapsed_ns: time since the previous evaluation (one control period).
DwellState dwell_step(const DwellState& state, bool condition, Nanoseconds elapsed_ns);

constexpr bool dwell_satisfied(const DwellState& state, Nanoseconds dwell_ns) {
  return state.holding && state.held_ns >= dwell_ns;
}

}  // namespace nmg::control
