#pragma once
// What a run starts, as data (ROS 2's launch file): one entry per process,
// derived from the scenario by a pure function (no I/O, no DDS). The first
// start, the restarts, processes.json and `nmg validate --plan` all read it.
#include <string>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/scenario/scenario.h"

namespace nmg::launcher {

enum class RestartPolicy {
  Never,      // a dead process stays dead: the plant ends the run, a dead relay's breaker stays as it is
  OnRequest,  // a new process may take a dead one's place, with replacement_arguments(): when a scheduled
              // `restart:` fault is due (docs/faults.md) or on `nmg fault DIR restart NAME`
};
std::string to_string(RestartPolicy p);

struct LaunchEntry {
  ProcessId who;                       // its name is to_string(who): plant, agent3, relay2
  std::string executable;              // file name in the run's bin folder
  std::vector<std::string> arguments;  // may hold the placeholders of RunValues
  RestartPolicy restart = RestartPolicy::Never;
};
using LaunchPlan = std::vector<LaunchEntry>;

// The plant, one ibr_agent per IBR, one breaker_relay per breaker, in that
// order; in a secure run each also takes the run's security folder.
LaunchPlan make_launch_plan(const Scenario& s);

// The entry of `name` (to_string of its ProcessId), else nullptr.
const LaunchEntry* find_entry(const LaunchPlan& plan, const std::string& name);

// Values only known when a run starts. The defaults are the placeholders the
// plan's arguments hold, so a plan prints as `--domain <domain>`.
struct RunValues {
  std::string bin_dir = "<bin>";
  std::string scenario = "<scenario>";
  std::string out = "<out>";
  std::string domain = "<domain>";
  std::string run_epoch_ns = "<run-epoch-ns>";
  std::string parent_pid = "<parent-pid>";
  std::string run_token = "<run-token>";
  std::string security_dir = "<security-dir>";  // secure runs only (docs/security.md)
};

// argv of the entry's process: bin_dir/executable, then the arguments with
// each placeholder replaced by its value.
std::vector<std::string> command_line(const LaunchEntry& e, const RunValues& v);

// What a replacement process takes after command_line(): it rejoins a running
// run under the participant id of a free replacement slot.
std::vector<std::string> replacement_arguments(const std::string& participant_id);

// Words joined by spaces: a command line to print.
std::string joined(const std::vector<std::string>& words);

}  // namespace nmg::launcher
