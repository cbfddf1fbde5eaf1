#pragma once
// One breaker relay's tick: the latch of Fig. 4 fed with the second-stage
// sync flags (Fig. 3) of the IBRs on the breaker's sides, each flag used only
// when fresh. Stale, missing or lost data never sets the latch: the relay
// closes only on positive, current evidence from every side. Added to the
// paper's scheme: a voltage check across the breaker itself (the voltage
// element of an ANSI 25 sync-check relay), which the Fig. 2 checks at the
// PCCs cannot see (tie_voltage_matching.h).
#include <span>

#include "nmg/control/breaker_latch_fig4.h"
#include "nmg/control/neighbour_data.h"

namespace nmg::control {

struct RelayLogicParams {
  // A sync flag older than this is not evidence. SyncStatus is sent every
  // control tick; 0.5 s (45 ticks at 11.1 ms) covers scenario latency and
  // jitter and still refuses a silent agent within half a second (chosen).
  Nanoseconds sync_max_age_ns = 500 * kNsPerMilli;
  // The largest |V_a - V_b| across the open breaker (per unit, the sides as
  // the plant measures them) at which the latch may set: 2 %, what Table I's
  // 1 % per side allows between two sides (chosen; IEEE 1547's is 3 % above
  // 1.5 MVA). 0 turns the check off (the paper's scheme as published).
  double max_tie_voltage_difference = 0.02;
};

struct RelaySideSync {
  MgId ibr_id = 0;
  bool sync = false;  // IBR_SYNC of that side (Fig. 3 output)
  SampleAge age;
};

struct RelayLogicInputs {
  std::span<const RelaySideSync> sides;  // the IBRs of the MGs the breaker joins
  bool open_command = false;  // operator / scenario open, or a trip reported by the breaker
  // |V_a - V_b| across the breaker, per unit; NaN from a plant that does not
  // measure it (then the check cannot refuse: the stand-in plant has no circuit).
  double tie_voltage_difference = 0.0;
};

struct RelayLogicOutputs {
  BreakerLatchState latch;   // the next state
  bool all_sides_synced = false;  // the sides' flags this tick
  bool tie_voltage_ok = false;    // the voltage check across the breaker this tick
  bool close_command = false;     // BREAKER_CLOSE
};

RelayLogicOutputs relay_logic_step(const RelayLogicParams& params, const BreakerLatchState& latch,
                                   const RelayLogicInputs& in);

}  // namespace nmg::control
