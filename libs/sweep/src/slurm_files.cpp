#include "nmg/sweep/slurm_files.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "nmg/sweep/run_status.h"
#include "nmg/sweep/sweep_plots.h"

namespace nmg::sweep {

namespace {

// Chosen: what a run needs beyond its timeout (the results stage, fig6.png, start-up).
constexpr double kSlurmMarginS = 300;

// A shell single-quoted word.
std::string sh(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

std::string slurm_time_limit(double timeout_s) {
  const long total = static_cast<long>(std::ceil(timeout_s + kSlurmMarginS + kKillGraceS));
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
  return buf;
}

std::string runs_list(const std::vector<std::string>& ids) {
  std::string out;
  for (const auto& id : ids) out += id + "\n";
  return out;
}

std::string array_script(const SlurmJob& job, const SweepPlan& plan) {
  // The run's command with its folder left to the task: the same arguments as the local backend's.
  std::vector<std::string> argv = run_arguments(job.nmg, "@RUN@", plan);
  std::string command;
  for (const std::string& a : argv) {
    std::string word = sh(a);
    for (std::size_t at; (at = word.find("@RUN@")) != std::string::npos;) word.replace(at, 5, "'\"$run\"'");
    command += (command.empty() ? "" : " ") + word;
  }
  char timeout[32];
  std::snprintf(timeout, sizeof timeout, "%g", plan.timeout_s);
  std::ostringstream o;
  o << "#!/bin/bash\n"
    << "# Sweep " << plan.name << ": one Slurm array task per line of runs.txt (written by nmg sweep\n"
    << "# --backend slurm, docs/sweeps.md). Submit: sbatch --array=0-" << (job.tasks ? job.tasks - 1 : 0)
    << " run_array.sh\n"
    << "# Then: nmg sweep --collect " << job.sweep_dir << "\n"
    << "#SBATCH --job-name=" << "nmg-sweep-" + file_name_part(plan.name) << "\n"
    << "#SBATCH --cpus-per-task=" << job.resources.cpus_per_task << "\n"
    << "#SBATCH --mem=" << job.resources.mem << "\n"
    << "#SBATCH --time=" << slurm_time_limit(plan.timeout_s) << "\n";
  if (!job.resources.partition.empty()) o << "#SBATCH --partition=" << job.resources.partition << "\n";
  o << "#SBATCH --output=" << job.sweep_dir << "/slurm/logs/%A_%a.out\n"
    << "set -u\n"
    << "sweep=" << sh(job.sweep_dir) << "\n"
    << "cd " << sh(job.work_dir) << " || exit 1\n"
    << "id=$(sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$sweep/slurm/runs.txt\")\n"
    << "if [ -z \"$id\" ]; then echo \"no run for task $SLURM_ARRAY_TASK_ID\" >&2; exit 2; fi\n"
    << "run=\"$sweep/runs/$id\"\n"
    << "rm -f \"$run/exit_status\"\n"
    << "start=$(date +%s.%N)\n"
    << "timeout --kill-after=" << kKillGraceS << " " << timeout << " " << command << " > \"$run/nmg_run.out\" 2>&1\n"
    << "code=$?\n"
    << "end=$(date +%s.%N)\n"
    << "# \"<exit code> <wall seconds>\" (run_status.h); written whole, so a half-written file is never read.\n"
    << "awk -v c=\"$code\" -v a=\"$start\" -v b=\"$end\" 'BEGIN { printf \"%d %.3f\\n\", c, b - a }' > \"$run/exit_status.tmp\"\n"
    << "mv \"$run/exit_status.tmp\" \"$run/exit_status\"\n"
    << "exit 0  # a failed run is a row of sweep.csv, not a failed task\n";
  static_assert(kTimedOutCode == 124, "timeout(1) exits 124 when it stopped the command");
  return o.str();
}

std::vector<std::string> sbatch_arguments(const std::string& sbatch, const SlurmJob& job) {
  std::string array = "--array=0-" + std::to_string(job.tasks ? job.tasks - 1 : 0);
  if (job.resources.max_parallel > 0) array += "%" + std::to_string(job.resources.max_parallel);
  return {sbatch, array, job.sweep_dir + "/slurm/run_array.sh"};
}

}  // namespace nmg::sweep
