#pragma once
// `nmg run`: one scenario, every process of it, supervised to the end.
#include <optional>
#include <string>

namespace nmg::launcher {

struct RunOptions {
  std::string scenario_path;
  std::string out_dir;
  std::string bin_dir;             // where plant, ibr_agent, breaker_relay live
  bool in_process = false;         // run every core in this process, no DDS
  std::optional<int> domain_id;    // overrides the scenario's
  double wall_timeout_s = 0;       // 0: none
  bool quiet = false;
  bool secure = false;             // DDS-Security, as the scenario's security.enabled (docs/security.md)
  bool plots = true;               // fig6.png and comtrade/ in the results stage (off: --no-plots)
  std::string hosts;               // netns | single: overrides the scenario's hosts.mode; "": the scenario's
};

// A run's security folder (secure runs, docs/security.md).
std::string security_dir_of(const std::string& out_dir);

// Exit code: 0 completed, 1 failed or interrupted (results marked
// incomplete), 2 bad input (InputError propagates to the caller).
int run_scenario(const RunOptions& opt);

}  // namespace nmg::launcher
