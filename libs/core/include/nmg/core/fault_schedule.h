#pragma once
// Scheduled process faults, in control ticks: who leaves the run (killed,
// paused) and who comes back (resumed, restarted) at which tick. Every process
// reads the same schedule from the scenario, so the plant (which decides the
// membership of each tick), the faulted process itself and the in-process
// reference all act on it at the same tick: a scheduled fault is reproducible.
#include <optional>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg {

enum class ProcessFaultKind { Kill, Pause, Restart };

struct ProcessFault {
  ProcessFaultKind kind = ProcessFaultKind::Kill;
  ProcessId target;
  Tick at_tick = 0;     // the first tick the fault is in force
  Tick until_tick = 0;  // Pause only: the tick it is back in the run
};

class FaultSchedule {
 public:
  FaultSchedule() = default;
  // Throws std::invalid_argument for a restart with no earlier kill of its
  // target, a pause that ends before it starts, or faults of one target that overlap.
  explicit FaultSchedule(std::vector<ProcessFault> faults);

  const std::vector<ProcessFault>& faults() const { return faults_; }
  bool empty() const { return faults_.empty(); }

  // The schedule keeps `who` out of the run at tick k (killed and not yet
  // restarted, or paused).
  bool out_at(ProcessId who, Tick k) const;
  // The fault that takes `who` out exactly at tick k (Kill or Pause), if any.
  std::optional<ProcessFaultKind> leaves_at(ProcessId who, Tick k) const;
  // The first tick after k at which the schedule brings `who` back, if any.
  std::optional<Tick> returns_after(ProcessId who, Tick k) const;
  // A restart of `who` is scheduled after tick k.
  bool restarts_after(ProcessId who, Tick k) const;
  // A new process replaces `who` at tick k.
  bool restarts_at(ProcessId who, Tick k) const;

 private:
  // The ticks [from, to) a fault keeps its target out; a kill lasts until the
  // target's next restart (or the end of the run). Built once: the plant asks
  // out_at of every process at every tick.
  struct OutInterval {
    ProcessId who;
    Tick from, to;
  };
  static constexpr Tick kForever = INT64_MAX;

  std::vector<ProcessFault> faults_;  // by target, then time
  std::vector<OutInterval> out_;
};

}  // namespace nmg
