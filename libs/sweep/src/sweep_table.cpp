#include "nmg/sweep/sweep_table.h"

#include <cstdio>
#include <set>
#include <sstream>

namespace nmg::sweep {

namespace {

// Run facts of summary.json that are not metrics of the physics, or that sweep.csv has
// in a column of its own (seed, status, wall time).
bool is_left_out(const std::string& key) {
  static const std::set<std::string> left_out{"scenario", "name", "seed", "completed", "incomplete_reason",
                                              "mode", "last_tick", "domain_id", "shm_files_removed",
                                              "wall_time_s", "metric_parameters"};
  return left_out.count(key) > 0;
}

void flatten(const nlohmann::json& j, const std::string& prefix, MetricValues& out) {
  for (const auto& [key, value] : j.items()) {
    const std::string name = prefix.empty() ? key : prefix + "." + key;
    if (prefix.empty() && is_left_out(key)) continue;
    if (value.is_object()) flatten(value, name, out);
    else if (value.is_number()) out[name] = value.dump();
    else if (value.is_boolean()) out[name] = value.get<bool>() ? "true" : "false";
    else if (value.is_null()) out[name] = "";
    // Strings (plot_error) and arrays (closings, stable_reasons, processes_lost) are no columns.
  }
}

}  // namespace

MetricValues metric_values(const nlohmann::json& summary) {
  MetricValues out;
  if (summary.is_object()) flatten(summary, "", out);
  return out;
}

std::vector<std::string> metric_columns(const std::vector<RunResult>& results) {
  std::set<std::string> names;
  for (const auto& r : results)
    if (r.summary)
      for (const auto& [name, value] : metric_values(*r.summary)) names.insert(name);
  return {names.begin(), names.end()};
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string sweep_csv(const SweepPlan& plan, const std::vector<RunResult>& results) {
  const std::vector<std::string> metrics = metric_columns(results);
  std::ostringstream out;
  out << "id";
  for (const auto& f : plan.fields) out << "," << csv_field(f);
  out << ",seed,status,reason,wall_time_s";
  for (const auto& m : metrics) out << "," << csv_field(m);
  out << "\n";
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    const SweepRun& run = plan.runs[i];
    const RunResult& r = results.at(i);
    out << run.id;
    for (const auto& v : run.values) out << "," << csv_field(v.second);
    char wall[32] = "";
    if (r.verdict) std::snprintf(wall, sizeof wall, "%.3f", r.wall_time_s);
    out << "," << run.seed << "," << (r.verdict ? to_string(r.verdict->status) : "pending") << ","
        << csv_field(r.verdict ? r.verdict->reason : "") << "," << wall;
    const MetricValues values = r.summary ? metric_values(*r.summary) : MetricValues{};
    for (const auto& m : metrics) {
      const auto it = values.find(m);
      out << "," << (it == values.end() ? "" : it->second);
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace nmg::sweep
