#pragma once
// nmg fault DIR ACTION PROCESS: a fault on demand against a running NMG, from
// another shell (docs/faults.md). kill, pause and resume signal the process
// directly (SIGKILL, SIGSTOP, SIGCONT): what the run then does is what it does
// for a real crash or hang. restart asks the run's launcher to start a new
// process for a dead agent, which then asks the plant to let it rejoin. short
// leaves an on-demand short for the plant (recording/short_requests.h), at a bus
// the run's scenario declared in fault_points.
#include <string>

#include "nmg/scenario/on_demand_short.h"

namespace nmg::launcher {

struct FaultCommandOptions {
  std::string dir;      // the running run's --out folder
  std::string action;   // kill | pause | resume | restart | short
  std::string process;  // agent<i> | relay<b>; not with short
  OnDemandShortOptions short_fault;  // short only
};

// Where the launcher picks up on-demand restart requests.
std::string restart_request_dir(const std::string& out_dir);

// Exit code: 0 done, 2 bad input (no running run in DIR, unknown process or action, a short
// at a bus the scenario did not declare or with bad options).
int fault_command(const FaultCommandOptions& opt);

}  // namespace nmg::launcher
