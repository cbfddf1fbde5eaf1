#include "report_command.h"

#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "nmg/core/input_error.h"
#include "nmg/results/metrics_json.h"
#include "nmg/results/report_text.h"
#include "nmg/results/run_folder.h"
#include "nmg/results/run_results.h"
#include "nmg/scenario/scenario_loader.h"
#include "results.h"

namespace nmg::launcher {

namespace {

namespace fs = std::filesystem;

void require_file(const fs::path& path) {
  if (!fs::is_regular_file(path)) throw InputError(path.string(), "file", "missing: not the folder of a run");
}

// The run facts of an earlier summary.json; an empty object if the run left none.
nlohmann::json earlier_summary(const fs::path& path) {
  if (!fs::exists(path)) return nlohmann::json::object();
  try {
    nlohmann::json j = nlohmann::json::parse(results::read_text_file(path.string()));
    if (j.is_object()) return j;
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string(), "file", std::string("not valid JSON: ") + e.what());
  }
  throw InputError(path.string(), "file", "not a JSON object");
}

std::string facts_line(const nlohmann::json& summary) {
  if (!summary.contains("completed")) return "no run facts (the run left no summary.json)";
  std::string line = summary.value("completed", false) ? "completed" : "INCOMPLETE";
  if (summary.contains("incomplete_reason")) line += " (" + summary.value("incomplete_reason", "") + ")";
  char times[96];
  std::snprintf(times, sizeof times, ", %.3f s simulated in %.2f s wall", summary.value("sim_time_s", 0.0),
                summary.value("wall_time_s", 0.0));
  return line + times;
}

bool has_event_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("events_", 0) == 0 && e.path().extension() == ".jsonl") return true;
  }
  return false;
}

}  // namespace

int report_command(const ReportOptions& opt) {
  const fs::path dir(opt.dir);
  if (!fs::is_directory(dir)) throw InputError(opt.dir, "DIR", "not a folder");
  require_file(dir / "scenario.yaml");
  require_file(dir / "plant.csv");
  const Scenario s = load_scenario((dir / "scenario.yaml").string());
  // A run across machines leaves events_*.jsonl on each (docs/deployment.md): merged once copied together.
  if (has_event_files(dir)) merge_events(opt.dir);
  nlohmann::json summary = earlier_summary(dir / "summary.json");
  results::ResultsOptions options;
  options.plots = opt.plots;
  const results::RunResults res = results::write_run_results(opt.dir, s, summary.value("completed", false), options);
  results::replace_results_fields(summary, res.summary_fields);
  write_json_file((dir / "summary.json").string(), summary);
  std::vector<std::string> written = res.written;
  written.push_back("summary.json");
  std::fputs(results::report_text(s, res.metrics, res.closings, facts_line(summary), written, res.warnings).c_str(), stdout);
  return 0;
}

}  // namespace nmg::launcher
