#include "node_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "domain_lock.h"
#include "interrupt_flag.h"
#include "launch_plan.h"
#include "node_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/dds/shm_cleanup.h"
#include "nmg/models/model_checks.h"
#include "nmg/recording/event_log.h"
#include "nmg/recording/output_files.h"
#include "nmg/recording/progress_file.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/yaml_extends.h"
#include "results.h"
#include "supervisor.h"

namespace nmg::launcher {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

namespace {

// How long a stopped node's process has to leave before SIGKILL, as `nmg run`'s children.
constexpr std::chrono::milliseconds kStopGrace{1500};

ProcessId selected_process(const NodeOptions& opt) {
  const std::string where = "nmg node";
  if (opt.process == "plant") {
    if (opt.id) throw InputError(where, "plant", "takes no number");
    return {Role::Plant, 0};
  }
  if (opt.process != "agent" && opt.process != "relay") {
    throw InputError(where, opt.process, "expected plant, agent N or relay B");
  }
  if (!opt.id || *opt.id < 1 || *opt.id > kMaxIds) {
    throw InputError(where, opt.process, "needs its number: agent N (IBR id) or relay B (breaker id)");
  }
  return {opt.process == "agent" ? Role::Agent : Role::Relay, static_cast<std::uint16_t>(*opt.id)};
}

// The node's own options: --peers and --address together, a unicast address, no profiles then.
void check_node_transport(const Scenario& s, const NodeOptions& opt) {
  if (opt.peers.empty() != opt.address.empty()) {
    throw InputError("nmg node", opt.peers.empty() ? "--address" : "--peers",
                     "--peers and --address go together: the machines of the run, and this machine's own address "
                     "among them (the only one DDS then uses)");
  }
  if (!opt.address.empty() && !is_unicast_ipv4(opt.address)) {
    throw InputError("nmg node", "--address", "'" + opt.address + "' is not a unicast IPv4 address");
  }
  if (!opt.address.empty() && !s.dds.profiles_xml.empty()) {
    throw InputError(s.source_file, "dds.profiles_xml", "--peers sets the node's own transports: not with profiles");
  }
}

}  // namespace

void refuse_what_needs_the_launcher(const Scenario& s) {
  if (s.security.enabled) {
    throw InputError(s.source_file, "security.enabled",
                     "a secure run's keys and certificates are made by `nmg run`'s launcher: not with `nmg node`");
  }
  if (!s.faults.processes.empty()) {
    throw InputError(s.source_file, "faults",
                     "kills, pauses and restarts are carried out by `nmg run`'s launcher: not with `nmg node`");
  }
  if (!s.faults.wire.empty()) {
    throw InputError(s.source_file, "faults", "a fault with `wire: true` needs test hosts (`nmg run --hosts netns`)");
  }
}

namespace {

struct LastEvents {
  bool startup_failed = false;
  std::string last;  // "kind: detail" of the process's last event
};

// Why the process ended, from its events file (its log often has no line on it).
LastEvents last_events(const std::string& events_file) {
  std::ifstream in(events_file);
  LastEvents out;
  for (std::string line; std::getline(in, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    if (!j.is_object()) continue;  // a partial last line
    const std::string kind = j.value("kind", "");
    out.startup_failed = out.startup_failed || kind == "startup_failed";
    out.last = kind + ": " + j.value("detail", "");
  }
  return out;
}

}  // namespace

int node_command(const NodeOptions& opt) {
  const ProcessId who = selected_process(opt);
  Scenario s = load_scenario(opt.scenario_path);
  models::check_models(s);
  refuse_what_needs_the_launcher(s);
  check_node_transport(s, opt);
  const LaunchPlan plan = make_launch_plan(s);
  const std::string name = to_string(who);
  const LaunchEntry* entry = find_entry(plan, name);
  if (!entry) throw InputError(s.source_file, name, "the scenario's run has no such process");
  if (opt.startup_timeout_ms) s.dds.startup_timeout_ns = *opt.startup_timeout_ms * 1'000'000;

  const std::string out = opt.out_dir.empty() ? default_node_out_dir(opt.domain_id) : opt.out_dir;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) throw InputError(out, "--out", "cannot create the output folder: " + ec.message());
  // Held by this node and its process; the other nodes on this machine share it.
  DomainLock lock = DomainLock::share(opt.domain_id);
  const DomainLock only_one = DomainLock::claim_process(opt.domain_id, name);
  // What `nmg report` reads with the outputs, from every node alike.
  std::ofstream(out + "/scenario.yaml") << resolved_yaml_text(opt.scenario_path);
  // An earlier run's files that this node reads back at the end: a process that fails
  // before it writes its own must not be judged by them. The others' files are theirs.
  fs::remove(recording::events_path(out, who));
  if (who.role == Role::Plant) {
    fs::remove(out + "/progress.json");
    fs::remove(out + "/summary.json");
  }

  NodeValues values;
  values.run.bin_dir = opt.bin_dir;
  values.run.scenario = fs::absolute(opt.scenario_path).lexically_normal().string();
  values.run.out = out;
  values.run.domain = std::to_string(opt.domain_id);
  // Each node's own start: wall_time_s in its events counts from it (no clock
  // of another machine is involved in a lockstep run).
  values.run.run_epoch_ns = std::to_string(recording::wall_clock_ns());
  values.run.parent_pid = std::to_string(getpid());
  values.run.run_token = opt.run_token;
  values.address = opt.address;
  if (!opt.peers.empty()) values.peer_locators = node_peer_locators(opt.peers, s, opt.domain_id);
  values.startup_timeout_ms = opt.startup_timeout_ms;

  install_interrupt_handlers();
  dds::ShmJanitor janitor(opt.domain_id);
  Supervisor sup;
  const std::string log = out + "/" + name + ".log";
  const auto t0 = SteadyClock::now();
  const pid_t pid = sup.spawn(who, node_argv(*entry, values), log);
  std::fprintf(stderr, "nmg node %s: started (pid %d) on domain %d, log %s\n", name.c_str(), static_cast<int>(pid),
               opt.domain_id, log.c_str());
  std::optional<ChildExit> exit;
  auto last_observed = SteadyClock::now() - std::chrono::seconds(1);
  while (!exit) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (SteadyClock::now() - last_observed >= std::chrono::seconds(1)) {
      last_observed = SteadyClock::now();
      janitor.observe(sup.running_pids());
    }
    for (const auto& e : sup.reap()) exit = e;
    if (!exit && interrupted()) {
      const auto ended = sup.terminate_all(kStopGrace);
      if (!ended.empty()) exit = ended.back();
      break;
    }
  }
  const double wall_s = std::chrono::duration<double>(SteadyClock::now() - t0).count();
  janitor.clean();
  const bool ok = exit && !exit->signaled && exit->exit_code == 0;
  const auto progress = recording::read_progress(out);
  const Tick ticks = progress ? progress->tick : 0;
  if (who.role == Role::Plant) {
    RunOutcome outcome;
    outcome.completed = ok;
    outcome.incomplete_reason = ok ? "" : (interrupted() ? "interrupted by a signal" : exit->describe());
    outcome.ticks_run = ticks;
    outcome.wall_time_s = wall_s;
    outcome.domain_id = opt.domain_id;
    write_run_facts(out, s, outcome);
  }
  if (ok) {
    const std::string ticks_text = who.role == Role::Plant ? ", " + std::to_string(ticks) + " ticks" : "";
    std::fprintf(stderr, "nmg node %s: done, %.2f s wall%s, outputs in %s\n", name.c_str(), wall_s, ticks_text.c_str(),
                 out.c_str());
    return 0;
  }
  const std::string how = exit ? exit->describe() : "stopped";
  const LastEvents events = last_events(recording::events_path(out, who));
  if (events.startup_failed && !interrupted()) {  // a stop signal also ends the start-up wait
    std::fprintf(stderr,
                 "nmg node %s: did not find its peers within the start-up timeout of %.3f s "
                 "(dds.startup_timeout_ms, or --startup-timeout-ms): %s; see %s\n",
                 name.c_str(), static_cast<double>(s.dds.startup_timeout_ns) * 1e-9, how.c_str(), log.c_str());
  } else {
    const std::string why = events.last.empty() ? last_log_line(log) : events.last;
    std::fprintf(stderr, "nmg node %s: %s%s after %.2f s: %s (see %s)\n", name.c_str(),
                 interrupted() ? "interrupted, " : "", how.c_str(), wall_s, why.c_str(), log.c_str());
  }
  return 1;
}

}  // namespace nmg::launcher
