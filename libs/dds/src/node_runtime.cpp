#include "nmg/dds/node_runtime.h"

#include <csignal>
#include <limits>
#include <cstdio>
#include <sys/prctl.h>
#include <thread>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "nmg/core/input_error.h"
#include "nmg/dds/duration.h"
#include "nmg/dds/shm_cleanup.h"
#include "nmg/dds/topics.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/wiring.h"

namespace nmg::dds {

namespace {

volatile std::sig_atomic_t g_stop = 0;
int g_parent_pid = 0;

extern "C" void on_stop_signal(int) {
  g_stop = 1;
  // If the orderly shutdown hangs, the default SIGALRM action ends the process.
  alarm(2);
}

void install_signals(int parent_pid) {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, nullptr);
  sigaction(SIGINT, &sa, nullptr);
  g_parent_pid = parent_pid;
  if (parent_pid > 0) {
    // The launcher's death (even SIGKILL) becomes our SIGTERM.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent_pid) g_stop = 1;  // it died before prctl
  }
}

// The launcher's janitor removes a run's shared-memory files at its end; a
// launcher killed by SIGKILL cannot. Fast DDS does not always remove its port
// files when every participant of a run closes at once (seen on a loaded 2-core
// machine: up to 9 port files left), so each process of an orphaned run removes
// the files of the run's domain that no live process holds: the last one out
// leaves none.
// Safe for other runs: the children inherit the launcher's lock on the domain id
// (domain_lock.h), so no other run takes this domain while any of them lives.
void clean_up_after_a_dead_launcher(int domain_id) {
  if (g_parent_pid <= 0 || getppid() == g_parent_pid) return;
  alarm(0);  // the stop signal's 2 s alarm guards the shutdown, not this scan
  ShmJanitor(domain_id).clean();
}

}  // namespace

ParticipantSpec participant_spec(const NodeArgs& args, const Scenario& s, ProcessId self) {
  const Wiring w = make_wiring(s);
  const int id = args.participant_id >= 0 ? args.participant_id : w.participant_index(self);
  ParticipantSpec spec{args.domain_id, self, id, w.discovery_range(), s.time.control_period_ns,
                       std::nullopt, std::nullopt, std::nullopt};
  if (!args.host_address.empty()) spec.host = HostNetwork{args.host_address, args.peers, !s.faults.wire.empty()};
  if (!args.run_token.empty()) spec.run_token = parse_run_token(args.run_token);
  if (!args.security_dir.empty()) {
    spec.security = security_files(args.security_dir, self);
  } else if (s.security.enabled) {
    throw InputError(s.source_file, "security.enabled",
                     "a secure run's process needs --security-dir (the launcher passes it; run it with `nmg run`)");
  }
  return spec;
}

bool stop_requested() { return g_stop != 0 || (g_parent_pid > 0 && getppid() != g_parent_pid); }

int node_main(int argc, char** argv, Role role,
              const std::function<int(const NodeArgs&, const Scenario&)>& body) {
  NodeArgs args;
  CLI::App app{"NMG " + role_name(role) + " process (started by the launcher, `nmg run`)"};
  app.add_option("--scenario", args.scenario_path, "scenario YAML file")->required();
  app.add_option("--out", args.out_dir, "output folder")->required();
  app.add_option("--domain", args.domain_id, "DDS domain id of the run")->required()->check(CLI::Range(0, 232));
  if (role == Role::Agent || role == Role::Relay) {
    app.add_option("--id", args.id, role == Role::Agent ? "IBR id" : "breaker id")->required();
  }
  app.add_option("--run-epoch-ns", args.run_epoch_ns, "wall-clock start of the run (ns since epoch)");
  app.add_option("--parent-pid", args.parent_pid, "exit when this process exits");
  app.add_flag("--restarted", args.restarted,
               "replaces a killed process mid-run: appends to its outputs, joins at the first clock it sees");
  // 119: the last id whose ports fit in the domain's block of 250 (7400 + 250 d + 11 + 2 id).
  app.add_option("--participant-id", args.participant_id,
                 "DDS participant id (default: the process's own in the run; the launcher gives a replacement a new one)")
      ->check(CLI::Range(0, 119));
  app.add_option("--run-token", args.run_token,
                 "12 hex digits: the run's token, in every participant's GUID prefix (only owners' writers count)")
      ->check([](const std::string& t) { return parse_run_token(t) ? "" : "expected 12 lower-case hex digits"; });
  app.add_option("--security-dir", args.security_dir,
                 "a secure run's security folder (docs/security.md): CA, certificates, keys, signed documents");
  app.add_option("--host-address", args.host_address,
                 "on a test host (docs/deployment.md): its IPv4 address, the only one DDS uses");
  app.add_option("--peers", args.peers, "on a test host: the run's discovery locators, address:port, comma-separated")
      ->delimiter(',');
  app.add_option("--startup-timeout-ms", args.startup_timeout_ms,
                 "in place of the scenario's dds.startup_timeout_ms (`nmg node`, docs/deployment.md); its bounds: >= 10, "
                 "and no overflow in ns")
      ->check(CLI::Range(std::int64_t{10}, std::numeric_limits<std::int64_t>::max() / 1'000'000));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  install_signals(args.parent_pid);
  spdlog::set_pattern("[%H:%M:%S.%e] [" + to_string(ProcessId{role, args.id}) + "] %v");
  int code = 1;
  try {
    Scenario s = load_scenario(args.scenario_path);
    if (args.startup_timeout_ms) s.dds.startup_timeout_ns = *args.startup_timeout_ms * 1'000'000;
    code = body(args, s);  // the participant is deleted by now
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    code = 2;
  } catch (const std::exception& e) {
    spdlog::error("failed: {}", e.what());
    code = 1;
  }
  clean_up_after_a_dead_launcher(args.domain_id);
  return code;
}

StatusWriter::StatusWriter(DdsContext& ctx)
    : writer_(ctx.writer<msg::ProcessStatusPubSubType>(kProcessStatusTopic, QosClass::State, 0)), self_(ctx.self()) {}

void StatusWriter::publish(msg::ProcessState state, const std::string& detail) {
  msg::ProcessStatus st;
  st.role(static_cast<msg::Role>(self_.role));
  st.id(self_.id);
  st.state(state);
  st.detail(detail.substr(0, 255));
  writer_.publish(st, 0);
}

void StatusWriter::publish_and_wait(msg::ProcessState state, const std::string& detail, std::int64_t limit_ns) {
  publish(state, detail);
  writer_.raw()->wait_for_acknowledgments(duration_of(limit_ns));
}

RunControlReader::RunControlReader(DdsContext& ctx)
    : reader_(ctx.reader<msg::RunControlPubSubType>(kRunControlTopic, QosClass::State, 0)) {}

std::vector<msg::RunControl> RunControlReader::poll() {
  std::vector<msg::RunControl> out;
  reader_.take_all([&](const msg::RunControl& rc, const fdds::SampleInfo&) { out.push_back(rc); });
  return out;
}

bool wait_for(const std::function<bool()>& done, std::int64_t timeout_ns) {
  // Plain polling: the wait set would return at once for samples nobody
  // takes yet (heartbeats), and start-up is not latency critical.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(timeout_ns);
  while (!done()) {
    if (stop_requested() || std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

}  // namespace nmg::dds
