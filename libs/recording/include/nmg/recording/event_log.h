#pragma once
// Events of one process, one JSON object per line, with simulated and wall
// time. Written outside the time-critical path (events are rare).
#include <cstdio>
#include <string>

#include "nmg/core/sim_time.h"

namespace nmg::recording {

class EventLog {
 public:
  EventLog() = default;
  // run_epoch_ns: the launcher's wall-clock start of the run (CLOCK_REALTIME).
  // append: a restarted process continues the file of the one it replaces.
  EventLog(const std::string& path, std::string source, std::int64_t run_epoch_ns, ControlClock clock,
           bool append = false);
  ~EventLog();
  EventLog(const EventLog&) = delete;
  EventLog& operator=(const EventLog&) = delete;

  void log(Tick tick, const std::string& kind, const std::string& detail);
  void flush();

 private:
  std::FILE* file_ = nullptr;
  std::string source_;
  std::int64_t run_epoch_ns_ = 0;
  ControlClock clock_;
};

std::int64_t wall_clock_ns();

}  // namespace nmg::recording
