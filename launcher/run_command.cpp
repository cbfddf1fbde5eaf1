#include "run_command.h"

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "control_channel.h"
#include "domain_lock.h"
#include "fault_actions.h"
#include "fault_command.h"
#include "interrupt_flag.h"
#include "launch_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/core/replacement_slots.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/wiring.h"
#include "nmg/scenario/yaml_extends.h"
#include "nmg/recording/event_log.h"
#include "nmg/models/in_process_run.h"
#include "nmg/models/model_checks.h"
#include "nmg/recording/output_files.h"
#include "nmg/recording/progress_file.h"
#include "nmg/recording/short_requests.h"
#include "results.h"
#include "security_material.h"
#include "nmg/dds/shm_cleanup.h"
#include "nmg/dds/writer_owner.h"
#include "supervisor.h"
#include "test_hosts.h"
#include "wire_fault_actions.h"

namespace nmg::launcher {

namespace fs = std::filesystem;
using SteadyClock = std::chrono::steady_clock;

namespace {

void prepare_out_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir, "--out", "cannot create the output folder: " + ec.message());
  // Outputs of an earlier run in the same folder would mix with this one's
  // (and a secure run's keys, should its launcher have been killed, go too).
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".csv" || ext == ".jsonl" || ext == ".json" || ext == ".log") fs::remove(e.path());
  }
  fs::remove_all(security_dir_of(dir));
  fs::remove_all(recording::short_requests_dir(dir));  // an earlier run's would act at tick 0
}

RunWallBreakdown wall_breakdown(SteadyClock::time_point spawned, std::optional<SteadyClock::time_point> first_tick,
                                std::optional<SteadyClock::time_point> plant_exit, SteadyClock::time_point end) {
  const auto seconds = [](auto from, auto to) { return std::chrono::duration<double>(to - from).count(); };
  const auto plant_done = plant_exit.value_or(end);
  const auto ticking_from = first_tick.value_or(plant_done);  // no tick: start-up until the plant went
  return {seconds(spawned, ticking_from), seconds(ticking_from, plant_done), seconds(plant_done, end)};
}

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  void update(const std::string& out_dir) {
    if (!enabled_ || SteadyClock::now() - last_ < std::chrono::milliseconds(500)) return;
    last_ = SteadyClock::now();
    if (auto p = recording::read_progress(out_dir)) {
      const double rtf = p->wall_time_s > 0 ? p->sim_time_s / p->wall_time_s : 0.0;
      std::fprintf(stderr, "\rnmg: t = %.2f s of %.2f s, real-time factor %.2f   ", p->sim_time_s,
                   p->sim_time_s * static_cast<double>(p->last_tick) / static_cast<double>(std::max<std::int64_t>(p->tick, 1)),
                   rtf);
    }
  }
  void done() {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  bool enabled_;
  SteadyClock::time_point last_{};
};

// The plant itself may stop answering (paused, deadlocked): its progress file
// then stops moving. Given the stall timeout plus a lease, the run is stopped.
class PlantWatch {
 public:
  explicit PlantWatch(const Scenario& s)
      : limit_(std::chrono::nanoseconds(s.dds.stall_timeout_ns + s.dds.lease_ns)) {}
  bool stalled(const std::optional<recording::Progress>& p) {
    if (!p) return false;  // not started: the start-up timeout governs
    if (p->tick != last_tick_) {
      last_tick_ = p->tick;
      last_change_ = SteadyClock::now();
    }
    return SteadyClock::now() - last_change_ > limit_;
  }

 private:
  std::chrono::nanoseconds limit_;
  std::int64_t last_tick_ = -1;
  SteadyClock::time_point last_change_ = SteadyClock::now();
};

struct DdsRun {
  const Scenario& s;
  const RunOptions& opt;
  std::string scenario_abs;
  std::int64_t epoch;
  recording::EventLog& events;
  RunOutcome& outcome;
  LaunchPlan plan = make_launch_plan(s);
  const TestHosts* hosts = nullptr;  // a test-host run's (docs/deployment.md)

  // The entry's command line, on a test host with its address and peers.
  std::vector<std::string> argv_of(const LaunchEntry& e, const RunValues& values) const {
    std::vector<std::string> argv = command_line(e, values);
    if (hosts) {
      const auto extra = host_arguments(hosts->plan(), e.who);
      argv.insert(argv.end(), extra.begin(), extra.end());
    }
    return argv;
  }
  std::string netns_of(ProcessId who) const { return hosts ? hosts->netns_path(who) : std::string(); }

  Tick current_tick() const {
    auto p = recording::read_progress(opt.out_dir);
    return p ? p->tick : 0;
  }

  void note_lost(const ChildExit& e) {
    const Tick k = current_tick();
    events.log(k, "process_lost", e.describe());
    outcome.lost.push_back({to_string(e.who), s.clock().seconds_of(k), e.describe()});
  }

  int go() {
    DomainLock lock = DomainLock::acquire(opt.domain_id ? opt.domain_id : s.dds.domain_id);
    outcome.domain_id = lock.id();
    dds::ShmJanitor janitor(lock.id());
    // Before the channel, whose participant binds to the bridge's address; gone after it.
    std::optional<TestHosts> test_hosts;
    std::optional<dds::HostNetwork> launcher_host;
    if (s.hosts.mode == HostsMode::Netns) {
      test_hosts.emplace(make_host_plan(plan, s, lock.id()));
      hosts = &*test_hosts;
      launcher_host =
          dds::HostNetwork{hosts->plan().bridge_address, peer_locators(hosts->plan()), !s.faults.wire.empty()};
      events.log(0, "test_hosts_ready",
                 std::to_string(plan.size()) + " network namespaces on bridge " + hosts->plan().bridge + ", subnet " +
                     hosts->plan().subnet);
    }
    // Made for this run's domain; private keys removed when `security` goes.
    std::optional<SecurityMaterial> security;
    if (s.security.enabled) {
      security.emplace(security_dir_of(opt.out_dir), s, lock.id());
      char took[64];
      std::snprintf(took, sizeof took, "%.2f s", security->seconds_taken());
      events.log(0, "security_ready",
                 "CA, " + std::to_string(plan.size() + 1) + " identities and permissions made in " + took);
    }
    ControlChannel channel(lock.id(), s,
                           security ? std::optional(security->files_of({Role::Launcher, 0})) : std::nullopt,
                           launcher_host);
    // In every child's GUID prefix: readers take a per-sender topic only from its owner.
    const dds::RunToken token = dds::random_run_token();
    Supervisor sup;
    ReplacementSlots replacement_slots(Wiring::kReplacementIds);  // each replacement's participant id
    const ProcessId plant{Role::Plant, 0};
    const RunValues values{opt.bin_dir,          scenario_abs,           opt.out_dir,          std::to_string(lock.id()),
                           std::to_string(epoch), std::to_string(getpid()), dds::to_hex(token),
                           security ? security->dir() : std::string()};
    auto log_path = [&](const LaunchEntry& e) { return opt.out_dir + "/" + to_string(e.who) + ".log"; };
    // A new process in place of a dead agent, or a restart_refused event when no participant id is free.
    auto respawn = [&](const LaunchEntry& e, const std::string& why) {
      const std::string name = to_string(e.who);
      const auto slot = replacement_slots.take(e.who, sup.running());
      if (!slot) {
        events.log(current_tick(), "restart_refused",
                   name + ": all " + std::to_string(Wiring::kReplacementIds) +
                       " participant ids for replacements are held by running replacements");
        return;
      }
      const int participant = make_wiring(s).replacement_participant_index(*slot);
      std::vector<std::string> argv = argv_of(e, values);
      const auto extra = replacement_arguments(std::to_string(participant));
      argv.insert(argv.end(), extra.begin(), extra.end());
      sup.spawn(e.who, argv, log_path(e), true, netns_of(e.who));
      events.log(current_tick(), "process_restarted",
                 name + " (" + why + "; participant id " + std::to_string(participant) + ")");
      write_process_table(sup, values);
    };
    // The scenario's loader admits `restart:` faults for agents only, the entries with RestartPolicy::OnRequest.
    FaultActions faults(s.faults.processes, sup, [&](ProcessId who) {
      if (const LaunchEntry* e = find_entry(plan, to_string(who)); e && e->restart == RestartPolicy::OnRequest) {
        respawn(*e, "scheduled restart");
      }
    });
    std::optional<WireFaultActions> wire;
    if (test_hosts) wire.emplace(s.faults.wire, s.clock(), *test_hosts, events);
    for (const auto& e : plan) sup.spawn(e.who, argv_of(e, values), log_path(e), false, netns_of(e.who));
    write_process_table(sup, values);
    events.log(0, "processes_started", std::to_string(plan.size()) + " processes");

    ProgressLine progress(!opt.quiet);
    const auto t0 = SteadyClock::now();
    std::optional<ChildExit> plant_exit;
    std::string stop_reason;
    auto last_observed = SteadyClock::now() - std::chrono::seconds(1);
    bool ticking = false;
    std::optional<SteadyClock::time_point> first_tick_at, plant_exit_at;
    PlantWatch plant_watch(s);
    while (!plant_exit && stop_reason.empty()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      // Every second, and once the first tick is out: by then every process has its
      // segment, so one killed within the next second is not missed.
      const bool first_tick = !ticking && recording::read_progress(opt.out_dir).has_value();
      ticking = ticking || first_tick;
      if (first_tick) first_tick_at = SteadyClock::now();
      if (first_tick || SteadyClock::now() - last_observed >= std::chrono::seconds(1)) {
        last_observed = SteadyClock::now();
        janitor.observe(sup.running_pids());
      }
      for (const auto& e : sup.reap()) {
        if (e.who == plant) {
          plant_exit = e;
          plant_exit_at = SteadyClock::now();
        } else if (e.signaled || e.exit_code != 0) {
          // A follower exits 0 only after the final clock or a stop command.
          note_lost(e);
          channel.process_lost(e.who, e.describe());
          faults.on_exit(e, current_tick());
          // Before tick 0 the others are still matching against it: they
          // would wait for it until the start-up timeout. Fail at once.
          if (!recording::read_progress(opt.out_dir)) {
            const std::string log = opt.out_dir + "/" + to_string(e.who) + ".log";
            stop_reason = e.describe() + " during start-up (see " + to_string(e.who) + ".log): " + last_log_line(log);
          }
        }
      }
      faults.on_progress(current_tick());
      if (wire) wire->on_progress(current_tick());
      take_restart_requests(sup, respawn);
      if (interrupted()) stop_reason = "interrupted by a signal";
      if (plant_watch.stalled(recording::read_progress(opt.out_dir))) stop_reason = "the plant stopped making progress";
      if (opt.wall_timeout_s > 0 && std::chrono::duration<double>(SteadyClock::now() - t0).count() > opt.wall_timeout_s) {
        stop_reason = "wall-clock timeout";
      }
      progress.update(opt.out_dir);
    }
    progress.done();
    if (!plant_exit) {
      const std::string& why = stop_reason;
      events.log(current_tick(), "run_stopped", why);
      channel.stop(why);
      outcome.incomplete_reason = why;
    } else {
      // Followers leave on the final clock; give them a moment, then end them.
      const auto grace_end = SteadyClock::now() + std::chrono::seconds(3);
      while (sup.any_running() && SteadyClock::now() < grace_end) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        for (const auto& e : sup.reap()) {
          if (e.signaled || e.exit_code != 0) note_lost(e);
        }
      }
    }
    for (const auto& e : sup.terminate_all(std::chrono::milliseconds(1500))) {
      if (plant_exit && (e.signaled || e.exit_code != 0)) note_lost(e);
    }
    if (wire) wire->finish(current_tick());
    const auto end = SteadyClock::now();
    outcome.wall_time_s = std::chrono::duration<double>(end - t0).count();
    outcome.wall_breakdown = wall_breakdown(t0, first_tick_at, plant_exit_at, end);
    outcome.ticks_run = current_tick();
    outcome.completed = plant_exit && !plant_exit->signaled && plant_exit->exit_code == 0;
    if (plant_exit && !outcome.completed) {
      outcome.incomplete_reason = plant_exit->describe();
      events.log(outcome.ticks_run, "plant_failed", plant_exit->describe());
    }
    outcome.shm_files_removed = janitor.clean();
    return outcome.completed ? 0 : 1;
  }

  // `nmg fault DIR restart agent<i>` (fault_command.h): a new process for a
  // dead agent, which rejoins on its own.
  template <class Respawn>
  void take_restart_requests(const Supervisor& sup, Respawn& respawn) {
    const std::string dir = restart_request_dir(opt.out_dir);
    if (!fs::exists(dir)) return;
    for (const auto& f : fs::directory_iterator(dir)) {
      const std::string name = f.path().filename().string();
      fs::remove(f.path());
      const LaunchEntry* e = find_entry(plan, name);
      if (!e || e->restart != RestartPolicy::OnRequest) continue;
      const auto running = sup.running();
      if (std::find(running.begin(), running.end(), e->who) != running.end()) {
        events.log(current_tick(), "restart_refused", name + " is still running");
        continue;
      }
      respawn(*e, "on demand");
    }
  }

  // `launcher`, `domain_id` and `<name>: pid` are what `nmg fault` and the tests read; `plan` is
  // the launch plan with the run's values filled in (docs/outputs.md).
  void write_process_table(const Supervisor& sup, const RunValues& values) const {
    nlohmann::json j;
    j["launcher"] = getpid();
    j["domain_id"] = outcome.domain_id;
    for (const auto& who : sup.running()) j[to_string(who)] = *sup.pid_of(who);
    nlohmann::json entries = nlohmann::json::array();
    for (const auto& e : plan) {
      const auto argv = argv_of(e, values);
      entries.push_back({{"name", to_string(e.who)},
                         {"role", role_name(e.who.role)},
                         {"executable", argv.front()},
                         {"arguments", std::vector<std::string>(argv.begin() + 1, argv.end())},
                         {"restart", to_string(e.restart)}});
    }
    j["plan"] = entries;
    std::ofstream(opt.out_dir + "/processes.json") << j.dump(2) << "\n";
  }
};

}  // namespace

std::string security_dir_of(const std::string& out_dir) { return out_dir + "/security"; }

int run_scenario(const RunOptions& opt) {
  Scenario s = load_scenario(opt.scenario_path);
  if (opt.secure) s.security.enabled = true;
  if (!opt.hosts.empty()) s.hosts.mode = opt.hosts == "netns" ? HostsMode::Netns : HostsMode::Single;
  if (s.security.enabled && opt.in_process) {
    throw InputError(opt.scenario_path, "security.enabled", "a secure run needs DDS: not with --in-process");
  }
  if (s.hosts.mode == HostsMode::Netns) {
    if (opt.in_process) throw InputError(opt.scenario_path, "hosts.mode", "test hosts need DDS: not with --in-process");
    if (!s.dds.profiles_xml.empty()) {
      throw InputError(opt.scenario_path, "dds.profiles_xml", "test hosts set their own transports: not with profiles");
    }
    // Checked before anything is made or started (docs/deployment.md).
    if (const std::string missing = missing_privileges(!s.faults.wire.empty()); !missing.empty()) {
      throw InputError(opt.scenario_path, "hosts.mode", "netns: " + missing);
    }
  } else if (!s.faults.wire.empty()) {
    throw InputError(opt.scenario_path, "faults", "a fault with `wire: true` needs test hosts (hosts.mode: netns)");
  }
  models::check_models(s);
  prepare_out_dir(opt.out_dir);
  std::ofstream(opt.out_dir + "/scenario.yaml") << resolved_yaml_text(opt.scenario_path);
  install_interrupt_handlers();
  const std::int64_t epoch = recording::wall_clock_ns();
  RunOutcome outcome;
  int code = 1;
  {
    recording::EventLog events(recording::events_path(opt.out_dir, {Role::Launcher, 0}), "launcher", epoch, s.clock());
    if (opt.in_process) {
      outcome.in_process = true;
      // What `nmg fault DIR short` checks: the run's launcher (here, the whole run) is alive.
      std::ofstream(opt.out_dir + "/processes.json") << nlohmann::json{{"launcher", getpid()}, {"in_process", true}}.dump(2)
                                                     << "\n";
      const auto t0 = SteadyClock::now();
      const models::InProcessStats stats = models::run_in_process(s, opt.out_dir, epoch, interrupted);
      outcome.wall_time_s = std::chrono::duration<double>(SteadyClock::now() - t0).count();
      outcome.ticks_run = stats.ticks;
      outcome.completed = !stats.stopped;
      if (stats.stopped) {
        outcome.incomplete_reason = "interrupted by a signal";
        events.log(outcome.ticks_run, "run_stopped", outcome.incomplete_reason);
      }
      code = outcome.completed ? 0 : 1;
    } else {
      DdsRun run{s, opt, fs::absolute(opt.scenario_path).string(), epoch, events, outcome};
      code = run.go();
    }
    events.log(outcome.ticks_run, outcome.completed ? "run_completed" : "run_incomplete", outcome.incomplete_reason);
  }
  merge_events(opt.out_dir);
  write_summary(opt.out_dir, s, outcome, opt.plots);
  if (!opt.quiet) {
    std::fprintf(stderr, "nmg: %s: %s, %lld ticks, %.2f s wall, results in %s\n", s.name.c_str(),
                 outcome.completed ? "completed" : ("INCOMPLETE (" + outcome.incomplete_reason + ")").c_str(),
                 static_cast<long long>(outcome.ticks_run), outcome.wall_time_s, opt.out_dir.c_str());
  }
  return code;
}

}  // namespace nmg::launcher
