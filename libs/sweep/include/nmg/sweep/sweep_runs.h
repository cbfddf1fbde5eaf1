#pragma once
// A sweep's runs: every point of the product of the varied fields' values,
// each with every seed. A run's id says which point and seed it is
// (p003-s2), so it stays the same when the same sweep is run again (resume).
// The plan (plan.json in the sweep folder) is what `--collect` and a Slurm
// task read back. Pure.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nmg/sweep/run_scenario.h"
#include "nmg/sweep/sweep_spec.h"

namespace nmg::sweep {

struct SweepRun {
  std::string id;
  std::size_t point = 0;
  std::int64_t seed = 0;
  FieldValues values;  // one per varied field, in the sweep's order
};

struct SweepPlan {
  std::string name;
  RunMode mode = RunMode::InProcess;
  double timeout_s = 0;
  std::vector<std::string> fields;  // the varied paths, in order
  std::vector<SweepRun> runs;
};

// Points in the file's order with the last field changing fastest, seeds innermost.
SweepPlan expand_runs(const SweepSpec& spec);

// The command that runs one run in its folder (`nmg run`, quiet, --no-plots: a run's fig6.png and
// COMTRADE cost more than its metrics and a sweep draws its own plots; `nmg report RUN_DIR` draws
// them for one run later; in one process unless the mode is dds).
// No --wall-timeout: the backend's SIGTERM at the timeout stops a DDS run as cleanly (its processes
// ended, /dev/shm cleaned, summary written), and the run is then recorded as timed out, not failed.
std::vector<std::string> run_arguments(const std::string& nmg, const std::string& run_dir, const SweepPlan& plan);

nlohmann::json plan_to_json(const SweepPlan& plan);
// std::runtime_error if the JSON is not a plan.
SweepPlan plan_from_json(const nlohmann::json& j);

}  // namespace nmg::sweep
