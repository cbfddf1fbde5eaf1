#pragma once
// The sweep folder DIR (docs/sweeps.md): plan.json, runs/<id>/ with the run's
// run.yaml, what `nmg run` writes there, nmg_run.out (its output) and
// exit_status (how it ended, run_status.h), sweep.csv and plots/. Every result
// is read back from these files, so the local and the Slurm backend, a
// resumed sweep and `--collect` all give the same sweep.csv.
#include <string>
#include <vector>

#include "nmg/sweep/run_status.h"
#include "nmg/sweep/sweep_runs.h"
#include "nmg/sweep/sweep_table.h"

namespace nmg::sweep {

std::string run_dir(const std::string& dir, const SweepRun& run);

// Writes plan.json; InputError naming DIR if the folder cannot be made.
void write_plan(const std::string& dir, const SweepPlan& plan);
// InputError naming DIR/plan.json if it is missing or not a plan.
SweepPlan read_plan(const std::string& dir);

// Writes the run's run.yaml. True if the run is done: run.yaml was there with the same
// text (the same base, values and seed) and an exit_status exists. A run whose scenario
// changed loses its earlier exit_status.
bool prepare_run(const std::string& dir, const std::string& base_file, const SweepPlan& plan, const SweepRun& run);

void write_exit_status(const std::string& run_folder, const ExitStatus& e);
void clear_exit_status(const std::string& run_folder);

RunResult read_result(const std::string& dir, const SweepPlan& plan, const SweepRun& run);
std::vector<RunResult> read_results(const std::string& dir, const SweepPlan& plan);

// sweep.csv (written whole, then renamed into place).
void write_sweep_csv(const std::string& dir, const SweepPlan& plan, const std::vector<RunResult>& results);

}  // namespace nmg::sweep
