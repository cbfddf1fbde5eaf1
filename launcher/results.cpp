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

// What the plant's events say about reproducibility. A drop (lease, stall,
// the launcher's word) reopens its tick, so the run is the one with that
// process taken out at that tick by the schedule (docs/protocol.md,
// "Reopened ticks"); the drops are listed to say which. A rejoin after a drop
// is granted at whatever tick the request reaches the plant, and an on-demand
// short acts at whatever tick it is asked for: the run is the scenario's no
// longer from there.
struct PlantEventFacts {
  nlohmann::json drops = nlohmann::json::array();  // {process, tick, reason}
  std::optional<Tick> first_unreproducible;
  std::string cause;
};

void note_unreproducible(PlantEventFacts& f, Tick k, const std::string& cause) {
  if (f.first_unreproducible && *f.first_unreproducible <= k) return;
  f.first_unreproducible = k;
  f.cause = cause;
}

PlantEventFacts plant_event_facts(const std::string& out_dir) {
  std::ifstream in(recording::events_path(out_dir, {Role::Plant, 0}));
  PlantEventFacts f;
  for (std::string line; std::getline(in, line);) {
    try {
      const nlohmann::json e = nlohmann::json::parse(line);
      const std::string kind = e.value("kind", ""), detail = e.value("detail", "");
      const Tick k = e.value("tick", Tick{0});
      if (kind == "process_dropped") {
        const std::size_t colon = detail.find(": ");
        const std::string reason = colon == std::string::npos ? "" : detail.substr(colon + 2);
        // The schedule's own kills and pauses ("scheduled kill", PlantCore::apply_schedule)
        // are the scenario's: listing them would have them applied twice.
        if (!reason.starts_with("scheduled ")) {
          f.drops.push_back({{"process", detail.substr(0, colon)}, {"tick", k}, {"reason", reason}});
        }
      }
      if (kind == "process_joined" && detail.ends_with(": rejoined")) note_unreproducible(f, k, "rejoin after a drop");
      if (kind == "short_applied" && detail.find("(on demand;") != std::string::npos) {
        note_unreproducible(f, k, "on-demand short");
      }
    } catch (const std::exception&) {
      // a partial last line
    }
  }
  return f;
}

// Lockstep outcomes are a function of the scenario, the seed and the ticks of
// unscheduled drops until a rejoin or an on-demand short (docs/faults.md, "Reproducible").
void add_reproducibility(const std::string& out_dir, const Scenario& s, const RunOutcome& r, nlohmann::json& j) {
  std::optional<Tick> from;
  std::string why;
  // Both modes: an in-process run takes on-demand shorts too.
  PlantEventFacts f = plant_event_facts(out_dir);
  if (!r.in_process && s.time.mode == ClockMode::Realtime) {
    from = 0;
    why = "real-time mode";
  } else {
    from = f.first_unreproducible;
    why = f.cause;
  }
  j["unscheduled_drops"] = std::move(f.drops);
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
  if (r.wall_breakdown) {
    j["run_wall_s"] = {{"start_up", r.wall_breakdown->start_up_s},
                       {"ticks", r.wall_breakdown->ticks_s},
                       {"shutdown", r.wall_breakdown->shutdown_s}};
  }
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

void write_run_facts(const std::string& out_dir, const Scenario& s, const RunOutcome& r) {
  nlohmann::json j = run_facts(s, r);
  add_reproducibility(out_dir, s, r, j);
  write_json_file(out_dir + "/summary.json", j);
}

void write_json_file(const std::string& path, const nlohmann::json& j) { std::ofstream(path) << j.dump(2) << "\n"; }

}  // namespace nmg::launcher
