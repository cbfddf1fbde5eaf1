#pragma once
// The order of events.csv (docs/outputs.md): a function of the events alone,
// so two runs of the same scenario and seed list the events of a tick alike
// whatever order the processes' files were written or read in.
#include <cstddef>
#include <string>

#include "nmg/core/sim_time.h"

namespace nmg::results {

// Where an event stands: its tick, the process that logged it and its place
// in that process's own events file.
struct EventPlace {
  Tick tick = 0;
  std::string source;  // "plant", "agent<i>", "relay<b>", "launcher", or anything else
  std::string file;    // events_<process>.jsonl
  std::size_t line = 0;
};

// By tick; within a tick by source: the plant, the agents by id, the relays
// by id, the launcher, then any other source by name; within a source by
// file name and line (a process's own order is deterministic). The tick
// rules, not the line: an event a process logs late, stamped with an earlier
// tick, stands at that tick.
bool canonical_event_before(const EventPlace& a, const EventPlace& b);

}  // namespace nmg::results
