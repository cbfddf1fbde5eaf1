#include "nmg/control/breaker_latch_fig4.h"

namespace nmg::control {

BreakerLatchState breaker_latch_step(const BreakerLatchState& state, const BreakerLatchInputs& in) {
  if (in.reset) return BreakerLatchState{false, false};
  if (!in.set) return BreakerLatchState{state.close, true};
  return BreakerLatchState{state.close || state.armed, state.armed};
}

}  // namespace nmg::control
