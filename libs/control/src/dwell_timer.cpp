#include "nmg/control/dwell_timer.h"

namespace nmg::control {

DwellState dwell_step(const DwellState& state, bool condition, Nanoseconds elapsed_ns) {
  if (!condition) return DwellState{};
  if (!state.holding) return DwellState{true, 0};
  return DwellState{true, state.held_ns + elapsed_ns};
}

}  // namespace nmg::control
