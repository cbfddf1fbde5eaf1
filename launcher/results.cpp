#include "results.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>

#include <nlohmann/json.hpp>

#include "nmg/recording/output_files.h"
#include "nmg/results/event_order.h"
#include "nmg/results/metrics_json.h"
#include "nmg/results/run_results.h"

namespace nmg::launcher {

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void merge_events(const std::string& out_dir) {
  std::vector<std::pair<results::EventPlace, nlohmann::json>> events;
  for (const auto& e : std::filesystem::directory_iterator(out_dir)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("events_", 0) != 0 || e.path().extension() != ".jsonl") continue;
    std::ifstream in(e.path());
    std::string line;
    for (std::size_t index = 0; std::getline(in, line); ++index) {
      if (line.empty()) continue;
      try {
        nlohmann::json j = nlohmann::json::parse(line);
        results::EventPlace place{j.value("tick", Tick{0}), j.value("source", ""), name, index};
        events.emplace_back(std::move(place), std::move(j));
      } catch (const std::exception&) {
        // A process killed mid-write leaves a partial last line; skip it.
      }
    }
  }
  // By content only (tick, source rank, file order), not wall time: equal runs list equal events alike.
  std::sort(events.begin(), events.end(),
            [](const auto& a, const auto& b) { return results::canonical_event_before(a.first, b.first); });
  std::ofstream out(out_dir + "/events.csv");
  out << "sim_time_s,tick,wall_time_s,source,kind,detail\n";
  for (const auto& entry : events) {
    const nlohmann::json& e = entry.second;
    char times[64];
    std::snprintf(times, sizeof times, "%.6f,%lld,%.3f", e.value("sim_time_s", 0.0),
                  static_cast<long long>(e.value("tick", 0LL)), e.value("wall_time_s", 0.0));
    out << times << "," << csv_field(e.value("source", "")) << "," << csv_field(e.value("kind", "")) << ","
        << csv_field(e.value("detail", "")) << "\n";
  }
}

namespace {

// The first tick at which the plant dropped a process (lease, stall, the
// launcher's word): scheduled faults never drop, they act through the schedule.
std::optional<Tick> first_drop_tick(const std::string& out_dir) {
  std::ifstream in(recording::events_path(out_dir, {Role::Plant, 0}));
  std::optional<Tick> first;
  for (std::string line; std::getline(in, line);) {
    try {
      const nlohmann::json e = nlohmann::json::parse(line);
      if (e.value("kind", "") != "process_dropped") continue;
      const Tick k = e.value("tick", Tick{0});
      if (!first || k < *first) first = k;
    } catch (const std::exception&) {
      // a partial last line
    }
  }
  return first;
}

// Lockstep outcomes are a function of the scenario and seed until an unscheduled drop,
// whose tick depends on wall-clock timeouts (docs/outputs.md, "Reproducible").
void add_reproducibility(const std::string& out_dir, const Scenario& s, const RunOutcome& r, nlohmann::json& j) {
  std::optional<Tick> from;
  std::string why;
  if (!r.in_process && s.time.mode == ClockMode::Realtime) {
    from = 0;
    why = "real-time mode";
  } else if (!r.in_process) {
    from = first_drop_tick(out_dir);
    why = "unscheduled drop";
  }
  j["reproducible"] = !from.has_value();
  if (from) {
    j["unreproducible_from_tick"] = *from;
    j["unreproducible_from_s"] = s.clock().seconds_of(*from);
    j["unreproducible_cause"] = why;
  }
}

nlohmann::json run_facts(const Scenario& s, const RunOutcome& r) {
  const double sim_time_s = s.clock().seconds_of(r.ticks_run);
  nlohmann::json j;
  j["scenario"] = s.source_file;
  j["name"] = s.name;
  j["seed"] = s.seed;
  j["completed"] = r.completed;
  if (!r.completed) j["incomplete_reason"] = r.incomplete_reason;
  j["mode"] = r.in_process ? "in_process" : (s.time.mode == ClockMode::Lockstep ? "lockstep" : "realtime");
  j["ticks_run"] = r.ticks_run;
  j["last_tick"] = s.last_tick();
  j["sim_time_s"] = sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? sim_time_s / r.wall_time_s : 0.0;
  j["domain_id"] = r.domain_id;
  j["processes_lost"] = nlohmann::json::array();
  for (const auto& l : r.lost) {
    j["processes_lost"].push_back({{"process", l.process}, {"sim_time_s", l.sim_time_s}, {"detail", l.detail}});
  }
  j["shm_files_removed"] = r.shm_files_removed.size();
  return j;
}

void add_results(const std::string& out_dir, const Scenario& s, bool completed, bool plots, nlohmann::json& summary) {
  try {
    results::ResultsOptions options;
    options.plots = plots;
    const results::RunResults res = results::write_run_results(out_dir, s, completed, options);
    results::replace_results_fields(summary, res.summary_fields);
    for (const auto& w : res.warnings) std::fprintf(stderr, "nmg: warning: %s\n", w.c_str());
  } catch (const std::exception& e) {
    summary["results_error"] = e.what();
    std::fprintf(stderr, "nmg: warning: results not computed: %s\n", e.what());
  }
}

}  // namespace

void write_summary(const std::string& out_dir, const Scenario& s, const RunOutcome& r, bool plots) {
  nlohmann::json j = run_facts(s, r);
  add_reproducibility(out_dir, s, r, j);
  add_results(out_dir, s, r.completed, plots, j);
  write_json_file(out_dir + "/summary.json", j);
}

void write_json_file(const std::string& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2) << "\n"; }

}  // namespace nmg::launcher
