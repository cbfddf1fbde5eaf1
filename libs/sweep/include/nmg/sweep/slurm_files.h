#pragma once
// The Slurm backend's files in DIR/slurm/ (docs/sweeps.md): runs.txt, the ids
// of the runs to do, one a line, and run_array.sh, a job-array script whose
// task i runs line i + 1 of runs.txt exactly as the local backend would (the
// same `nmg run` command, the same exit_status file), so that `nmg sweep
// --collect DIR` reads both alike. Pure: the text only.
#include <string>
#include <vector>

#include "nmg/sweep/sweep_runs.h"

namespace nmg::sweep {

struct SlurmResources {
  int cpus_per_task = 1;
  std::string mem = "2G";  // sbatch --mem
  std::string partition;   // empty: the cluster's default
  int max_parallel = 0;    // the array's %N throttle; 0: none
};

struct SlurmJob {
  std::string nmg;        // absolute path of nmg on the cluster's nodes
  std::string sweep_dir;  // absolute; must be on a file system every node sees
  std::string work_dir;   // where `nmg sweep` ran: relative paths in scenarios resolve from it
  std::size_t tasks = 0;  // lines of runs.txt
  SlurmResources resources;
};

// sbatch --time: the run's own timeout plus a margin for start-up and the results stage.
std::string slurm_time_limit(double timeout_s);

std::string runs_list(const std::vector<std::string>& ids);
std::string array_script(const SlurmJob& job, const SweepPlan& plan);
// The command that submits it: sbatch --array=0-(tasks-1)[%max] DIR/slurm/run_array.sh
std::vector<std::string> sbatch_arguments(const std::string& sbatch, const SlurmJob& job);

}  // namespace nmg::sweep
