#pragma once
// sweep.csv: one row per run of the plan, in its order: id, the varied
// values, the seed, status (ok, failed, timeout; pending for a run with no
// result yet), reason, wall time, then every metric of the run's summary.json
// (docs/outputs.md): its numbers and flags, nested objects as dotted columns
// (closings_worst.max_abs_angle_deg, sync_time_s.3), the run facts that a
// column already holds or that say nothing about the physics left out. Pure.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nmg/sweep/run_status.h"
#include "nmg/sweep/sweep_runs.h"

namespace nmg::sweep {

struct RunResult {
  std::optional<RunVerdict> verdict;  // none: no result yet
  double wall_time_s = 0;
  std::optional<nlohmann::json> summary;
};

// A metric's value as sweep.csv writes it: a number (shortest round-trip text), true or false, or
// empty for null.
using MetricValues = std::map<std::string, std::string>;
MetricValues metric_values(const nlohmann::json& summary);

// The metric columns of all results: the union of their metrics, by name.
std::vector<std::string> metric_columns(const std::vector<RunResult>& results);

// `results[i]` belongs to `plan.runs[i]`.
std::string sweep_csv(const SweepPlan& plan, const std::vector<RunResult>& results);

// A CSV field, quoted if it holds a comma, a quote or a line break (RFC 4180).
std::string csv_field(const std::string& s);

}  // namespace nmg::sweep
