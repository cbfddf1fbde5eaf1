#pragma once
// Where a core reports what happened at a tick (a breaker closed, a sync flag
// rose): the DDS node and the in-process runner give each core its EventLog.
#include <functional>
#include <string>

#include "nmg/core/sim_time.h"

namespace nmg::sim {

using EventSink = std::function<void(Tick, const std::string& kind, const std::string& detail)>;

// A milestone of a control law at one tick, e.g. soft_start_done.
struct LogicEvent {
  std::string kind;
  std::string detail;
};

}  // namespace nmg::sim
