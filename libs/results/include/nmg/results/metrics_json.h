#pragma once
// The metrics as summary.json fields (docs/outputs.md). A metric that is not
// available, or not finite, is null.
#include <nlohmann/json.hpp>

#include "nmg/results/metrics.h"

namespace nmg::results {

nlohmann::json metrics_to_json(const Metrics& m, const MetricParams& p);

// Replaces every field the results stage writes (metrics, metric_parameters,
// closings, plot_error, results_error) in `summary` by those of `fields`, keeping the
// run facts: an earlier report's plot_error does not survive a clean one.
void replace_results_fields(nlohmann::json& summary, const nlohmann::json& fields);

}  // namespace nmg::results
