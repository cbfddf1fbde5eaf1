#pragma once
// The launcher's part of the scheduled process faults (docs/faults.md): the
// plant takes a faulted process out of the run and the process crashes or
// stops itself at the scheduled tick; the launcher resumes a paused one just
// before the plant needs it again and starts a new process in place of a
// killed agent due for a restart, which then joins at its scheduled tick.
#include <functional>
#include <set>

#include "nmg/core/fault_schedule.h"
#include "supervisor.h"

namespace nmg::launcher {

class FaultActions {
 public:
  // respawn(who): starts a replacement process for `who` (with --restarted).
  FaultActions(const FaultSchedule& schedule, Supervisor& sup, std::function<void(ProcessId)> respawn);

  // The plant is at tick k: resume each pause ending within the next two ticks.
  void on_progress(Tick k);
  // A child exited at about tick k. True if it was a scheduled kill whose
  // restart is due later, and a replacement was started.
  bool on_exit(const ChildExit& e, Tick k);

 private:
  const FaultSchedule& schedule_;
  Supervisor& sup_;
  std::function<void(ProcessId)> respawn_;
  std::set<std::size_t> resumed_;  // indices of the pauses already resumed
};

}  // namespace nmg::launcher
