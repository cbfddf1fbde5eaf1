// Test hosts on one machine (docs/deployment.md): the stand-in run with every
// process in a network namespace of its own, UDPv4 only over a bridge. Needs
// root; skipped with a message where network namespaces cannot be made.
#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "nmg_process.h"
#include "test_hosts.h"

namespace nmg::test {
namespace {

const std::string kStandin = source_path("configs/standin_7mg.yaml");
const std::vector<std::string> kRecorded = {"plant",  "agent1", "agent2", "agent3", "agent4", "agent5", "agent6",
                                            "agent7", "relay1", "relay2", "relay3", "relay4", "relay5", "relay6"};

// "" when namespaces can be made here, else why not.
std::string netns_impossible() {
  if (const std::string missing = launcher::missing_privileges(true); !missing.empty()) return missing;
  const std::string probe = "nmgprobe" + std::to_string(getpid());  // no run's name (host_plan.h)
  if (std::system(("ip netns add " + probe + " 2>/dev/null").c_str()) != 0) return "`ip netns add` fails here";
  [[maybe_unused]] const int deleted = std::system(("ip netns del " + probe).c_str());
  return "";
}

#define SKIP_WITHOUT_NETNS()                                                   \
  if (const std::string why = netns_impossible(); !why.empty()) {             \
    GTEST_SKIP() << "test hosts impossible here: " << why;                    \
  }

// Whatever the test's outcome, the run's test hosts go with it.
class HostsGuard {
 public:
  explicit HostsGuard(std::string out) : out_(std::move(out)) {}
  ~HostsGuard() {
    if (int d = domain(); d >= 0) launcher::remove_left_behind(d);
  }
  int domain() const {
    std::ifstream in(out_ + "/processes.json");
    if (!in) return -1;
    const auto j = nlohmann::json::parse(in, nullptr, false);
    return j.is_object() && j.contains("domain_id") ? j["domain_id"].get<int>() : -1;
  }

 private:
  std::string out_;
};

// A run across test hosts, started and past its first ticks. Members go in
// reverse: the launcher first, then whatever of its test hosts is left.
struct StartedRun {
  StartedRun(const std::string& scenario, const std::string& name)
      : out(fresh_dir(name)),
        guard(out),
        nmg({"run", scenario, "--out", out, "--hosts", "netns", "--quiet", "--no-plots"}) {
    ticking = wait_for_tick(out, 50, std::chrono::seconds(90));
    domain = guard.domain();
  }
  std::string out;
  HostsGuard guard;
  NmgProcess nmg;
  bool ticking = false;
  int domain = -1;
};

void expect_same_outputs(const std::string& a, const std::string& b) {
  for (const auto& f : kRecorded) {
    EXPECT_EQ(first_difference(a + "/" + f + ".csv", b + "/" + f + ".csv"), "") << f << ".csv differs";
  }
}

// The run's seconds per tick while ticking (summary.json's run_wall_s).
double seconds_per_tick(const std::string& out) {
  const auto summary = read_json(out + "/summary.json");
  return summary["run_wall_s"]["ticks"].get<double>() / summary["last_tick"].get<double>();
}

// Runs `scenario` across test hosts to the end; checks that it left no test host and used no shared memory.
// Returns its output folder.
std::string run_on_test_hosts(const std::string& scenario, const std::string& name) {
  StartedRun run(scenario, name);
  EXPECT_TRUE(run.ticking);
  EXPECT_EQ(launcher::existing_objects(run.domain).size(), 2 * kRecorded.size() + 1)
      << "a namespace and veth per host, a bridge";
  // SHM across namespaces would bypass the wire: no process may hold any.
  EXPECT_EQ(shm_files_of(child_pids(run.out)), std::set<std::string>{});
  const Finished f = run.nmg.wait(std::chrono::seconds(180));
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  EXPECT_EQ(launcher::existing_objects(run.domain), std::vector<std::string>{});
  const auto plan = read_json(run.out + "/processes.json")["plan"];
  for (const auto& e : plan) {
    const auto args = e["arguments"].get<std::vector<std::string>>();
    EXPECT_NE(std::find(args.begin(), args.end(), "--host-address"), args.end()) << e["name"];
  }
  return run.out;
}

TEST(TestHosts, RunAcrossTestHostsGivesTheSameSeriesAsOneHost) {
  SKIP_WITHOUT_NETNS();
  const std::string hosts = run_on_test_hosts(kStandin, "netns_hosts"), ref = fresh_dir("netns_ref");
  // The in-process run has no network at all; lockstep runs over DDS equal it byte for byte (lockstep_run_test).
  ASSERT_EQ(run_nmg({"run", kStandin, "--out", ref, "--in-process", "--quiet", "--no-plots"}).exit_code, 0);
  expect_same_outputs(hosts, ref);
  std::printf("[ measured ] test hosts, no loss: %.3f ms per tick\n", 1e3 * seconds_per_tick(hosts));
}

TEST(TestHosts, TenPercentWireLossOnOneAgentsHostLeavesTheSeriesIdentical) {
  SKIP_WITHOUT_NETNS();
  const std::string lossy = scenario_extending(
      kStandin, "wire_loss.yaml",
      "faults:\n  - {link: {host: agent3}, wire: true, loss: 0.1, at_s: 0.0, until_s: 6.0}");
  const std::string hosts = run_on_test_hosts(lossy, "netns_loss"), ref = fresh_dir("netns_loss_ref");
  ASSERT_EQ(run_nmg({"run", kStandin, "--out", ref, "--in-process", "--quiet", "--no-plots"}).exit_code, 0);
  expect_same_outputs(hosts, ref);
  // The loss was in force from the start (its window outlasts the run's 540 ticks)...
  const auto events = event_rows(hosts);
  EXPECT_LT(first_event(events, "launcher", "wire_fault", "agent3: 1 drop rule", 0.0), 0.1);
  // ...and dropped packets: about a tenth of agent3's, so surely more than a few.
  const auto drops =
      std::find_if(events.begin(), events.end(), [](const EventRow& r) { return r.kind == "wire_drops"; });
  ASSERT_NE(drops, events.end());
  const long dropped = std::stol(drops->detail.substr(drops->detail.find(": ") + 2));
  EXPECT_GT(dropped, 50) << drops->detail;
  std::printf("[ measured ] %s\n", drops->detail.c_str());
  std::printf("[ measured ] test hosts, 10 %% loss on agent3's host: %.3f ms per tick\n",
              1e3 * seconds_per_tick(hosts));
}

TEST(TestHosts, AnAgentsHostCutFromTheBridgeIsDroppedAndRejoins) {
  SKIP_WITHOUT_NETNS();
  // 12 s: after the cut ends at 3 s the rejoin must come before the end (it took about 1 s of run here).
  const std::string cut = scenario_extending(kStandin, "wire_cut.yaml",
                                             "time: {duration_s: 12.0}\n"
                                             "faults:\n  - {cut: {host: agent3}, wire: true, at_s: 1.0, until_s: 3.0}");
  const std::string out = fresh_dir("netns_cut");
  HostsGuard guard(out);
  const Finished f =
      run_nmg({"run", cut, "--out", out, "--hosts", "netns", "--quiet", "--no-plots"}, std::chrono::seconds(180));
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto events = event_rows(out);
  // Nothing gets through, so its liveliness lapses (dds.lease_ms) and the plant goes on without it...
  // The launcher sees the tick through the progress file, so the cut lands some ticks after 1.0 s.
  const double dropped = first_event(events, "plant", "process_dropped", "agent3: DDS liveliness lost", 1.0);
  EXPECT_LT(dropped, 3.0);
  // ...and once the cut is lifted at 3 s it is back in the run.
  const double joined = first_event(events, "plant", "process_joined", "agent3: rejoined", 3.0);
  EXPECT_LT(joined, 12.0);
  std::printf("[ measured ] cut 1.0-3.0 s: agent3 dropped at %.3f s, rejoined at %.3f s (simulated)\n", dropped,
              joined);
  const auto plant = csv_rows(out + "/plant.csv");
  EXPECT_NE(plant.back().find(",127,63"), std::string::npos) << plant.back();  // live agents 1-7, relays 1-6
}

TEST(TestHosts, SigkilledLauncherLeavesNothingAfterClean) {
  SKIP_WITHOUT_NETNS();
  StartedRun run(kStandin, "netns_killed");
  ASSERT_TRUE(run.ticking);
  const int domain = run.domain;
  const auto children = child_pids(run.out);
  ASSERT_EQ(kill(run.nmg.pid(), SIGKILL), 0);
  run.nmg.wait(std::chrono::seconds(10));
  // The children die with the launcher (PR_SET_PDEATHSIG), and with them the lock on the domain.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (std::any_of(children.begin(), children.end(), alive) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_FALSE(launcher::existing_objects(domain).empty()) << "a killed launcher cannot clean up: nothing to test";
  const Finished clean = run_nmg({"clean"});
  EXPECT_EQ(clean.exit_code, 0) << clean.stderr_text;
  EXPECT_EQ(launcher::existing_objects(domain), std::vector<std::string>{});
  EXPECT_FALSE(std::filesystem::exists(std::string(launcher::kRecordDir) + "/nmg" + std::to_string(domain) + ".txt"));
}

TEST(TestHosts, InterruptedRunRemovesItsTestHosts) {
  SKIP_WITHOUT_NETNS();
  StartedRun run(kStandin, "netns_interrupted");
  ASSERT_TRUE(run.ticking);
  ASSERT_FALSE(launcher::existing_objects(run.domain).empty());
  ASSERT_EQ(kill(run.nmg.pid(), SIGINT), 0);  // Ctrl-C
  EXPECT_EQ(run.nmg.wait(std::chrono::seconds(30)).exit_code, 1);  // interrupted
  EXPECT_EQ(launcher::existing_objects(run.domain), std::vector<std::string>{});
}

TEST(TestHosts, WithoutNetworkAdminTheRunFailsCleanlyAndStartsNothing) {
  SKIP_WITHOUT_NETNS();  // root here; the run itself drops the capabilities
  if (std::system("command -v setpriv >/dev/null") != 0) GTEST_SKIP() << "no setpriv (util-linux) to drop capabilities";
  const std::string out = fresh_dir("netns_unprivileged");
  HostsGuard guard(out);
  const std::string cmd = "setpriv --bounding-set=-net_admin,-sys_admin --inh-caps=-net_admin,-sys_admin " +
                          std::string(NMG_BIN_DIR) + "/nmg run " + kStandin + " --out " + out +
                          " --hosts netns --quiet 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string text;
  char buf[512];
  while (std::fgets(buf, sizeof buf, p)) text += buf;
  const int status = pclose(p);
  ASSERT_TRUE(WIFEXITED(status)) << text;
  EXPECT_EQ(WEXITSTATUS(status), 2) << text;
  EXPECT_NE(text.find("CAP_NET_ADMIN"), std::string::npos) << text;
  EXPECT_FALSE(std::filesystem::exists(out + "/processes.json")) << "processes were started";
  EXPECT_FALSE(std::filesystem::exists(out + "/plant.log"));
}

}  // namespace
}  // namespace nmg::test
