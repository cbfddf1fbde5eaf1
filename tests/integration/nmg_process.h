#pragma once
// Runs `nmg` as a child process for the end-to-end tests, and reads what a
// run leaves behind.
#include <chrono>
#include <limits>
#include <set>
#include <string>
#include <sys/types.h>
#include <vector>

#include <nlohmann/json.hpp>

namespace nmg::test {

struct Finished {
  int exit_code = -1;  // -1: had to be killed at the timeout
  std::string stderr_text;
};

class NmgProcess {
 public:
  // Starts bin/nmg with the arguments; stderr goes to a file of its own.
  explicit NmgProcess(const std::vector<std::string>& args);
  ~NmgProcess();
  pid_t pid() const { return pid_; }
  // Waits for the exit; kills the process group at the timeout.
  Finished wait(std::chrono::seconds timeout);

 private:
  pid_t pid_;
  std::string stderr_path_;
  bool reaped_ = false;
};

// NMG_TEST_HOOKS (docs/faults.md, "Test hooks") for the processes a run
// started while it is in scope inherit.
class ScopedHooks {
 public:
  explicit ScopedHooks(const std::string& hooks);
  ~ScopedHooks();
  ScopedHooks(const ScopedHooks&) = delete;
  ScopedHooks& operator=(const ScopedHooks&) = delete;
};

Finished run_nmg(const std::vector<std::string>& args, std::chrono::seconds timeout = std::chrono::seconds(120));

// A fresh, empty output folder for a test.
std::string fresh_dir(const std::string& name);
std::string source_path(const std::string& relative);
std::string read_text(const std::string& path);
nlohmann::json read_json(const std::string& path);
std::vector<std::string> csv_rows(const std::string& path);
// Writes the scenario at `path` with `from` replaced by `to` (first match).
std::string scenario_variant(const std::string& path, const std::string& name, const std::string& from,
                             const std::string& to);
// "" when the two files are equal, else their first differing line (numbered
// from 1, each side cut to 120 characters) or which one is shorter.
// Only the first `lines` lines count, if given.
std::string first_difference(const std::string& path_a, const std::string& path_b,
                             std::size_t lines = std::numeric_limits<std::size_t>::max());
// A scenario in the test folder that extends `base` (docs/scenario.md) with the YAML text
// `overrides` laid over it.
std::string scenario_extending(const std::string& base, const std::string& name, const std::string& overrides);

// Waits until the run's progress file reports at least `tick`.
bool wait_for_tick(const std::string& out_dir, long tick, std::chrono::seconds timeout);
// The DDS domain of a run that is still going (from its process table).
int domain_of_running(const std::string& out_dir);

// The pid of one child of a running run ("agent3"), from its processes.json.
pid_t pid_of(const std::string& out_dir, const std::string& name);
// Pids recorded in the run's processes.json, children only.
std::vector<pid_t> child_pids(const std::string& out_dir);
bool alive(pid_t pid);
// The shared-memory files the given processes have open or mapped now.
std::set<std::string> shm_files_of(const std::vector<pid_t>& pids);
// Those of `files` still in /dev/shm, plus Fast DDS port files of the
// domain's port range that no live process uses: what a run left behind.
std::vector<std::string> left_behind(const std::set<std::string>& files, int domain_id);

// One row of events.csv: simulated time, source, kind, detail (the details
// the plant writes have no commas).
struct EventRow {
  double t_s;
  std::string source, kind, detail;
  double wall_s = 0;  // from the launcher's start
};
std::vector<EventRow> event_rows(const std::string& out_dir);
// The first event of `kind` from `source` whose detail starts with `detail`, at or after
// `from_s`; +infinity if none.
double first_event(const std::vector<EventRow>& rows, const std::string& source, const std::string& kind,
                   const std::string& detail, double from_s);

}  // namespace nmg::test
