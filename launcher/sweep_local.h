#pragma once
// The local backend of `nmg sweep`: each run is an `nmg run` child process
// (Supervisor: its own process group, dying with the sweep), `jobs` at once;
// one past the plan's timeout is ended (SIGTERM, then SIGKILL) and recorded as
// timed out. Each run's end goes into its exit_status (run_status.h), from
// which sweep.csv is rebuilt as runs finish. SIGINT, SIGTERM or SIGHUP end the
// running children and leave their runs without a result, to be run again.
#include <string>
#include <vector>

#include "nmg/sweep/sweep_runs.h"

namespace nmg::launcher {

// `todo`: indices into plan.runs. False if interrupted.
bool run_local(const std::string& dir, const sweep::SweepPlan& plan, const std::vector<std::size_t>& todo, int jobs,
               const std::string& nmg);

}  // namespace nmg::launcher
