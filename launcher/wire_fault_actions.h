#pragma once
// The launcher's part of the wire faults (docs/deployment.md): as the plant's
// tick crosses a fault's window edge, the host's nftables table is rewritten
// (wire_rules.h) and the change logged. Rules act on real packets, so the
// tick a change lands at depends on timing; reliable topics make the results
// independent of it.
#include <map>
#include <vector>

#include "nmg/recording/event_log.h"
#include "test_hosts.h"

namespace nmg::launcher {

class WireFaultActions {
 public:
  WireFaultActions(const std::vector<WireFaultConfig>& faults, ControlClock clock, TestHosts& hosts,
                   recording::EventLog& events);
  // The plant is at tick k: bring every host's table to the faults in force at k.
  void on_progress(Tick k);
  // The run ends at tick k: log what each faulted host's rules dropped in all.
  void finish(Tick k);

 private:
  const std::vector<WireFaultConfig>& faults_;
  ControlClock clock_;
  TestHosts& hosts_;
  recording::EventLog& events_;
  std::map<ProcessId, std::string> applied_;  // each faulted host's current ruleset
  std::map<ProcessId, long> dropped_;         // by its earlier, replaced tables
};

}  // namespace nmg::launcher
