#pragma once
// One breaker relay's tick: the latch of Fig. 4 fed with the second-stage
// sync flags (Fig. 3) of the IBRs on the breaker's sides, each flag used only
// when fresh. Stale, missing or lost data never sets the latch: the relay
// closes only on positive, current evidence from every side.
#include <span>

#include "nmg/control/breaker_latch_fig4.h"
#include "nmg/control/neighbour_data.h"

namespace nmg::control {

struct RelayLogicParams {
  // A sync flag older than this is not evidence. SyncStatus is sent every
  // control tick; 0.5 s (45 ticks at 11.1 ms) covers scenario latency and
  // jitter and still refuses a silent agent within half a second (chosen).
  Nanoseconds sync_max_age_ns = 500 * kNsPerMilli;
};

struct RelaySideSync {
  MgId ibr_id = 0;
  bool sync = false;  // IBR_SYNC of that side (Fig. 3 output)
  SampleAge age;
};

struct RelayLogicInputs {
  std::span<const RelaySideSync> sides;  // the IBRs of the MGs the breaker joins
  bool open_command = false;  // operator / scenario open, or a trip reported by the breaker
};

struct RelayLogicOutputs {
  BreakerLatchState latch;   // the next state
  bool all_sides_synced = false;  // the latch's set input this tick
  bool close_command = false;     // BREAKER_CLOSE
};

RelayLogicOutputs relay_logic_step(const RelayLogicParams& params, const BreakerLatchState& latch,
                                   const RelayLogicInputs& in);

}  // namespace nmg::control
