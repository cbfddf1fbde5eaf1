#pragma once
// What a run leaves in its output folder besides each process's own files:
// the merged events table, summary.json (run facts and physical metrics) and
// the results stage of libs/results (timeseries.csv, fig6.png, COMTRADE).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nmg/scenario/scenario.h"

namespace nmg::launcher {

struct LostProcess {
  std::string process;
  double sim_time_s = 0;
  std::string detail;
};

// Where a DDS run's wall time went (summary.json run_wall_s): from the processes' spawn
// to the first tick (start-up: each process builds its models and matches the others),
// from there to the plant's exit (the ticks, and the plant's final wait for the last
// clock to be delivered), and the end (the followers leaving, the launcher ending
// stragglers). A phase not reached is 0.
struct RunWallBreakdown {
  double start_up_s = 0, ticks_s = 0, shutdown_s = 0;
};

struct RunOutcome {
  bool completed = false;
  std::string incomplete_reason;
  Tick ticks_run = 0;
  double wall_time_s = 0;
  int domain_id = -1;
  bool in_process = false;
  std::vector<LostProcess> lost;
  std::vector<std::string> shm_files_removed;
  std::optional<RunWallBreakdown> wall_breakdown;  // DDS runs
};

// Merges every events_*.jsonl into events.csv, in the canonical order of
// nmg/results/event_order.h (by tick, then source, then each file's order).
void merge_events(const std::string& out_dir);
// summary.json with the run facts, after the results stage (metrics,
// timeseries.csv, fig6.gp/png, comtrade/). A failing results stage never
// fails the run: it is a warning on stderr and plot_error / results_error.
// plots = false: no fig6.gp/png and no comtrade/ (`nmg run --no-plots`, sweeps).
void write_summary(const std::string& out_dir, const Scenario& s, const RunOutcome& r, bool plots = true);
// summary.json with the run facts alone: what the plant's `nmg node` leaves
// (docs/deployment.md); `nmg report DIR` adds the results once every process's
// outputs are in DIR.
void write_run_facts(const std::string& out_dir, const Scenario& s, const RunOutcome& r);
void write_json_file(const std::string& path, const nlohmann::json& j);

}  // namespace nmg::launcher
