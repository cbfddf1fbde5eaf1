#pragma once
// The verdict `stable` of summary.json and the reasons behind it.
#include <optional>
#include <string>
#include <vector>

#include "nmg/results/metric_params.h"
#include "nmg/results/run_tables.h"

namespace nmg::results {

struct Verdict {
  std::optional<bool> stable;        // null: cannot be judged (a metric it needs is not available)
  std::vector<std::string> reasons;  // why it is false or null; empty when true
};

// Where the first non-finite value of a table is ("plant.csv: ibr3_p_w = nan
// at t = 2.331 s"), if any.
std::optional<std::string> first_non_finite(const Table& t);

// stable = the run completed, every recorded value is finite,
// freq_dev_hz_final <= stable_max_freq_dev_hz and v_dev_pu_max_final <=
// stable_max_v_dev_pu. False if any of these fails; otherwise null if a
// metric is not available; otherwise true.
Verdict judge_stability(bool completed, const RunTables& t, std::optional<double> freq_dev_hz_final,
                        std::optional<double> v_dev_pu_max_final, const MetricParams& p);

}  // namespace nmg::results
