#pragma once
// Whom a stalled lockstep tick is blamed on (docs/protocol.md, "Liveliness and
// lost processes"). Every follower reports in its heartbeats the next tick it
// will handle and, while it waits for that tick, the agents whose samples it
// still misses. A follower that owes tick k's answer and misses nobody's
// sample is silent itself: blamed. One that misses the sample of a sender
// that has answered tick k waits for a sample that was written and lost below
// the link model (the sender wrote it before its answer): the sender is
// blamed, not the waiting receiver. A sender that has not answered either is
// judged on its own report. Pure: no DDS, no clock.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg {

struct FollowerReport {
  Tick next_tick = 0;            // the first tick it has not handled
  IdMask missing_samples_of = 0;  // agents whose samples due by next_tick it misses
};

struct StallBlame {
  ProcessId who;
  std::string reason;
};

// `waiting_*`: who has not answered tick k; `live_agents`: the agents in the run at k.
// Each process is blamed at most once; never an empty answer while someone is waiting.
std::vector<StallBlame> blame_stall(Tick k, IdMask waiting_agents, IdMask waiting_relays, IdMask live_agents,
                                    const std::function<std::optional<FollowerReport>(ProcessId)>& report_of);

}  // namespace nmg
