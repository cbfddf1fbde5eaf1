// The Slurm job array's files: what a task needs to find and run its run.
// (No real Slurm here: docs/sweeps.md says what was and was not tested.)
#include <gtest/gtest.h>

#include "nmg/sweep/run_status.h"
#include "nmg/sweep/slurm_files.h"

namespace nmg::sweep {
namespace {

SweepPlan plan_of(RunMode mode) {
  SweepPlan plan;
  plan.name = "loss study";
  plan.mode = mode;
  plan.timeout_s = 600;
  return plan;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(SlurmFiles, TheScriptPicksItsRunByTheTaskIndexAndRunsItAsTheLocalBackend) {
  SlurmJob job{"/opt/nmg/bin/nmg", "/scratch/sweep", "/home/u", 12, {}};
  job.resources.cpus_per_task = 2;
  job.resources.mem = "3G";
  job.resources.partition = "short";
  const std::string s = array_script(job, plan_of(RunMode::InProcess));
  EXPECT_EQ(s.rfind("#!/bin/bash\n", 0), 0u);
  EXPECT_TRUE(has(s, "#SBATCH --cpus-per-task=2\n"));
  EXPECT_TRUE(has(s, "#SBATCH --mem=3G\n"));
  EXPECT_TRUE(has(s, "#SBATCH --partition=short\n"));
  EXPECT_TRUE(has(s, "#SBATCH --time=" + slurm_time_limit(600) + "\n"));
  EXPECT_TRUE(has(s, "#SBATCH --job-name=nmg-sweep-loss_study\n"));
  EXPECT_TRUE(has(s, "#SBATCH --output=/scratch/sweep/slurm/logs/%A_%a.out\n"));
  // Task i runs line i + 1 of runs.txt (array indices start at 0, sed's lines at 1).
  EXPECT_TRUE(has(s, "sed -n \"$((SLURM_ARRAY_TASK_ID + 1))p\" \"$sweep/slurm/runs.txt\""));
  EXPECT_TRUE(has(s, "run=\"$sweep/runs/$id\""));
  EXPECT_TRUE(has(s, "timeout --kill-after=" + std::to_string(kKillGraceS) + " 600 '/opt/nmg/bin/nmg' 'run' "
                     "''\"$run\"'/run.yaml' '--out' ''\"$run\"'' '--quiet' '--no-plots' '--in-process' > \"$run/nmg_run.out\" 2>&1"))
      << s;
  EXPECT_TRUE(has(s, "> \"$run/exit_status.tmp\"\nmv \"$run/exit_status.tmp\" \"$run/exit_status\"\n"));
  EXPECT_TRUE(has(s, "cd '/home/u'"));
  EXPECT_FALSE(has(s, "--partition=\n"));
}

TEST(SlurmFiles, DdsRunsAreStoppedByTheTimeoutCommandAlone) {
  const std::string s = array_script({"/n", "/d", "/w", 1, {}}, plan_of(RunMode::Dds));
  EXPECT_TRUE(has(s, "timeout --kill-after=" + std::to_string(kKillGraceS) + " 600 '/n' 'run' "));
  EXPECT_FALSE(has(s, "--in-process"));
  EXPECT_FALSE(has(s, "--wall-timeout"));
  EXPECT_FALSE(has(s, "#SBATCH --partition"));
}

TEST(SlurmFiles, SbatchGetsOneTaskPerListedRun) {
  SlurmJob job{"/n", "/d", "/w", 12, {}};
  EXPECT_EQ(sbatch_arguments("/usr/bin/sbatch", job),
            (std::vector<std::string>{"/usr/bin/sbatch", "--array=0-11", "/d/slurm/run_array.sh"}));
  job.resources.max_parallel = 4;
  EXPECT_EQ(sbatch_arguments("sbatch", job)[1], "--array=0-11%4");
  EXPECT_EQ(runs_list({"p000-s1", "p001-s1"}), "p000-s1\np001-s1\n");
}

TEST(SlurmFiles, TimeLimitCoversTheTimeoutAndItsMargin) {
  EXPECT_EQ(slurm_time_limit(3600), "1:05:10");  // 3600 + 300 margin + 10 kill grace
  EXPECT_EQ(slurm_time_limit(30), "0:05:40");
}

}  // namespace
}  // namespace nmg::sweep
