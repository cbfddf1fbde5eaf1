#include "nmg/results/stability.h"

#include <cmath>
#include <filesystem>

#include "nmg/results/number_text.h"

namespace nmg::results {

namespace {

// One threshold check: adds a reason if the metric is missing or too large.
void check_limit(const char* name, std::optional<double> value, double limit, const char* unit, Verdict& v,
                 bool& missing) {
  if (!value) {
    missing = true;
    v.reasons.push_back(std::string(name) + " is not available");
  } else if (!(*value <= limit)) {
    v.stable = false;
    v.reasons.push_back(std::string(name) + " = " + short_number(*value) + " " + unit + " exceeds " +
                        short_number(limit) + " " + unit);
  }
}

}  // namespace

std::optional<std::string> first_non_finite(const Table& t) {
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    for (std::size_t c = 0; c < t.columns().size(); ++c) {
      if (std::isfinite(t.at(r, c))) continue;
      return std::filesystem::path(t.source()).filename().string() + ": " + t.columns()[c] + " = " +
             short_number(t.at(r, c)) + " at t = " + short_number(t.time_s(r)) + " s";
    }
  }
  return std::nullopt;
}

Verdict judge_stability(bool completed, const RunTables& t, std::optional<double> freq_dev_hz_final,
                        std::optional<double> v_dev_pu_max_final, const MetricParams& p) {
  Verdict v;
  v.stable = true;
  if (!completed) {
    v.stable = false;
    v.reasons.push_back("the run did not complete");
  }
  std::vector<const Table*> tables{&t.plant};
  for (const auto& [id, table] : t.agents) tables.push_back(&table);
  for (const auto& [id, table] : t.relays) tables.push_back(&table);
  for (const Table* table : tables) {
    if (const auto where = first_non_finite(*table)) {
      v.stable = false;
      v.reasons.push_back("not finite: " + *where);
    }
  }
  bool missing = false;
  check_limit("freq_dev_hz_final", freq_dev_hz_final, p.stable_max_freq_dev_hz, "Hz", v, missing);
  check_limit("v_dev_pu_max_final", v_dev_pu_max_final, p.stable_max_v_dev_pu, "pu", v, missing);
  if (missing && v.stable == true) v.stable = std::nullopt;
  return v;
}

}  // namespace nmg::results
