#pragma once
// The SR latch of paper Fig. 4 that holds BREAKER_CLOSE.
//   set:   every IBR on the breaker's sides reports IBR_SYNC = 1 (the caller
//          passes set only on fresh data, see relay_logic.h);
//   reset: an explicit open command (operator, scenario, or a protection trip
//          reported by the breaker). Reset dominates set.
// A sync flag that drops after closing never opens the breaker: once closed,
// the two MGs are one island and their post-closure transients (the paper's
// ~1 s) would violate Table I, so opening on it would make the breaker hunt;
// and losing communication must not split a healthy island. Protection, not
// this logic, opens on faults. After a reset the latch re-arms only once set
// has been seen low, so a still-high set cannot reclose right after a trip.
namespace nmg::control {

struct BreakerLatchState {
  bool close = false;  // BREAKER_CLOSE
  bool armed = true;   // may set; false from a reset until set is seen low
};

struct BreakerLatchInputs {
  bool set = false;
  bool reset = false;
};

BreakerLatchState breaker_latch_step(const BreakerLatchState& state, const BreakerLatchInputs& in);

}  // namespace nmg::control
