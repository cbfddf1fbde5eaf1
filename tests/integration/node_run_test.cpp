// Runs across machines (docs/deployment.md) rehearsed on one: `nmg plan`'s
// commands started as separate `nmg node` processes make the same run as the
// launcher's, a node that finds no peers gives up within its start-up timeout,
// and bad hosts files are refused naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>
#include <unistd.h>

#include "domain_lock.h"
#include "host_plan.h"
#include "launch_plan.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg_process.h"
#include "supervisor.h"
#include "test_hosts.h"

namespace nmg::test {
namespace {

const std::string kStandin = source_path("configs/standin_7mg.yaml");
// Beyond a node's start-up timeout: its own start (scenario, models, participant) and its
// orderly end, on a loaded 2-core machine.
constexpr std::chrono::seconds kGiveUpMargin{15};
// A stopped node's process: SIGTERM, SIGKILL after the node's 1.5 s grace (node_command.cpp), and a margin.
constexpr std::chrono::seconds kStoppedWithin{3};

// A DDS domain no run on this machine holds, shared with the test's nodes while the test
// holds it: no `nmg run` of a test beside it takes the id meanwhile.
launcher::DomainLock held_domain() {
  const int id = launcher::DomainLock::acquire(std::nullopt).id();
  return launcher::DomainLock::share(id);
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Every process of the scenario's run on `address`.
std::string hosts_yaml_on(const std::string& scenario, const std::string& address) {
  std::string text;
  for (const auto& e : launcher::make_launch_plan(load_scenario(scenario))) text += to_string(e.who) + ": " + address + "\n";
  return text;
}

// The command lines `nmg plan` printed, each split into words (the test's paths need no quotes).
std::vector<std::vector<std::string>> printed_commands(const std::string& out) {
  std::vector<std::vector<std::string>> commands;
  std::stringstream lines(out);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> words;
    std::stringstream in(line);
    for (std::string w; in >> w;) words.push_back(w);
    commands.push_back(words);
  }
  return commands;
}

// The processes `pid` started (its threads' children).
std::vector<pid_t> children_of(pid_t pid) {
  std::vector<pid_t> out;
  std::error_code ec;
  for (const auto& task : std::filesystem::directory_iterator("/proc/" + std::to_string(pid) + "/task", ec)) {
    std::ifstream in(task.path() / "children");
    for (pid_t child; in >> child;) out.push_back(child);
  }
  return out;
}

// `nmg plan`'s commands for a hosts.yaml with every process on 127.0.0.1, each
// started as a process of its own; each killed with its process group if the test fails.
struct NodesOnThisMachine {
  NodesOnThisMachine(const std::string& scenario, const std::string& dir, const std::string& out, int domain) {
    const Finished plan = run_nmg({"plan", scenario, "--hosts", write_file(dir, "hosts.yaml", hosts_yaml_on(scenario, "127.0.0.1")),
                                   "--domain", std::to_string(domain), "--out", out});
    commands = printed_commands(plan.stderr_text);  // NmgProcess gives stdout and stderr one file
    if (plan.exit_code != 0 || commands.size() != launcher::make_launch_plan(load_scenario(scenario)).size()) {
      why_not = "nmg plan: " + plan.stderr_text;
      return;
    }
    for (const auto& c : commands) nodes.push_back(std::make_unique<NmgProcess>(std::vector<std::string>(c.begin() + 1, c.end())));
    started = true;
  }
  // The node of `name` (plant, agent3), in plan order.
  NmgProcess& node(const std::string& name) {
    for (std::size_t i = 0; i < commands.size(); ++i) {
      const std::string n = commands[i][2] == "plant" ? "plant" : commands[i][2] + commands[i][3];
      if (n == name) return *nodes[i];
    }
    throw std::invalid_argument(name + " not in the plan");
  }
  std::vector<std::vector<std::string>> commands;
  std::vector<std::unique_ptr<NmgProcess>> nodes;
  bool started = false;
  std::string why_not;
};

TEST(NodeRun, NodesShareTheirDomainAndNoLauncherTakesIt) {
  const std::string dir = fresh_dir("node_domain_locks");
  const int id = launcher::DomainLock::acquire(std::nullopt, dir).id();
  {
    const auto a = launcher::DomainLock::share(id, dir), b = launcher::DomainLock::share(id, dir);
    EXPECT_THROW(launcher::DomainLock::acquire(id, dir), std::runtime_error);
    EXPECT_NE(launcher::DomainLock::acquire(std::nullopt, dir).id(), id) << "a free id is another";
  }
  const auto run = launcher::DomainLock::acquire(id, dir);
  EXPECT_THROW(launcher::DomainLock::share(id, dir), std::runtime_error) << "a node cannot join a launcher's domain";
}

TEST(NodeRun, OneNodePerProcessOfARunOnAMachine) {
  const std::string dir = fresh_dir("node_process_locks");
  const int id = 7;
  const auto agent3 = launcher::DomainLock::claim_process(id, "agent3", dir);
  EXPECT_THROW(launcher::DomainLock::claim_process(id, "agent3", dir), std::runtime_error) << "a second agent3 node";
  EXPECT_NO_THROW(launcher::DomainLock::claim_process(id, "agent4", dir));
  EXPECT_NO_THROW(launcher::DomainLock::claim_process(id + 1, "agent3", dir)) << "another run's agent3";
}

TEST(NodeRun, ABadHostsFileExitsTwoNamingTheFileAndTheProcess) {
  const std::string dir = fresh_dir("node_bad_hosts");
  std::string text = hosts_yaml_on(kStandin, "10.0.0.2");
  text.replace(text.find("agent3: 10.0.0.2"), 16, "agent3: 10.0.0.299");
  const std::string hosts = write_file(dir, "hosts.yaml", text);
  const Finished f = run_nmg({"plan", kStandin, "--hosts", hosts, "--domain", "5"});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(hosts + ": agent3: '10.0.0.299'"), std::string::npos) << f.stderr_text;
  const Finished missing = run_nmg({"plan", kStandin, "--hosts", write_file(dir, "few.yaml", "plant: 10.0.0.2\n"),
                                    "--domain", "5"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.stderr_text.find("few.yaml: agent1: missing"), std::string::npos) << missing.stderr_text;
  const Finished no_such = run_nmg({"node", "agent", "9", "--scenario", kStandin, "--domain", "5"});
  EXPECT_EQ(no_such.exit_code, 2);
  EXPECT_NE(no_such.stderr_text.find("agent9"), std::string::npos) << no_such.stderr_text;
}

// What every node would refuse (here a secure run, whose keys only `nmg run` makes), the plan
// refuses before it prints a command.
TEST(NodeRun, APlanForAScenarioNoNodeCanRunExitsTwo) {
  const std::string dir = fresh_dir("node_plan_secure");
  const std::string secure = scenario_extending(kStandin, "secure_standin.yaml", "security: {enabled: true}\n");
  const Finished f = run_nmg({"plan", secure, "--hosts", write_file(dir, "hosts.yaml", hosts_yaml_on(kStandin, "10.0.0.2")),
                              "--domain", "5"});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("security.enabled"), std::string::npos) << f.stderr_text;
}

TEST(NodeRun, ALoneAgentWithoutPeersGivesUpWithinItsTimeoutAndLeavesNothing) {
  const std::string out = fresh_dir("node_lone_agent");
  const launcher::DomainLock lock = held_domain();
  const int domain = lock.id();
  const int timeout_ms = 3000;
  const auto t0 = std::chrono::steady_clock::now();
  NmgProcess node({"node", "agent", "1", "--scenario", kStandin, "--domain", std::to_string(domain), "--out", out,
                   "--startup-timeout-ms", std::to_string(timeout_ms)});
  // What its process holds in /dev/shm while it waits: none of it may stay.
  std::set<std::string> held;
  std::vector<pid_t> started;
  while (alive(node.pid()) && std::chrono::steady_clock::now() - t0 < std::chrono::milliseconds(timeout_ms)) {
    for (pid_t c : children_of(node.pid())) {
      if (std::find(started.begin(), started.end(), c) == started.end()) started.push_back(c);
    }
    const auto files = shm_files_of(started);
    held.insert(files.begin(), files.end());
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  const Finished f = node.wait(std::chrono::seconds(timeout_ms / 1000) + kGiveUpMargin);
  const double took_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(f.exit_code, 1) << f.stderr_text;
  EXPECT_GE(took_s, timeout_ms * 1e-3) << "gave up before its timeout: " << f.stderr_text;
  EXPECT_LT(took_s, timeout_ms * 1e-3 + static_cast<double>(kGiveUpMargin.count()));
  EXPECT_NE(f.stderr_text.find("did not find its peers within the start-up timeout of 3.000 s"), std::string::npos)
      << f.stderr_text;
  ASSERT_EQ(started.size(), 1u) << "the node starts its one process";
  EXPECT_FALSE(alive(started[0]));
  EXPECT_FALSE(held.empty()) << "shared memory on: the test would not see files left behind";
  EXPECT_EQ(left_behind(held, domain), std::vector<std::string>{});
}

TEST(NodeRun, CtrlCEndsTheNodesProcessAndSaysSo) {
  const std::string out = fresh_dir("node_interrupted");
  const launcher::DomainLock lock = held_domain();
  NmgProcess node({"node", "relay", "2", "--scenario", kStandin, "--domain", std::to_string(lock.id()), "--out", out});
  std::vector<pid_t> started;
  const auto t0 = std::chrono::steady_clock::now();
  while (started.empty() && std::chrono::steady_clock::now() - t0 < kGiveUpMargin) {
    started = children_of(node.pid());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_EQ(started.size(), 1u);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // its participant made, waiting for peers
  ASSERT_EQ(kill(node.pid(), SIGINT), 0);
  const auto interrupted_at = std::chrono::steady_clock::now();
  const Finished f = node.wait(kStoppedWithin + kGiveUpMargin);
  EXPECT_LT(std::chrono::steady_clock::now() - interrupted_at, kStoppedWithin);
  EXPECT_EQ(f.exit_code, 1) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("nmg node relay2: interrupted"), std::string::npos) << f.stderr_text;
  EXPECT_FALSE(alive(started[0]));
}

TEST(NodeRun, TheNodesOfThePlanTogetherMakeTheSameRunAsTheLauncher) {
  // The reduced paper case (averaged inverters, EMT plant), 2 s: past the 0.5 s soft start.
  const std::string scenario = scenario_extending(
      source_path("configs/ieee123_nmg7_averaged.yaml"), "node_paper.yaml",
      "time: {duration_s: 2.0}\nplant: {emt: {feeder: " + source_path("configs/ieee123/IEEE123Master.dss") + "}}");
  const std::string dir = fresh_dir("node_run"), out = dir + "/out", ref = fresh_dir("node_run_ref");
  const launcher::DomainLock lock = held_domain();
  const int domain = lock.id();
  NodesOnThisMachine run(scenario, dir, out, domain);
  ASSERT_TRUE(run.started) << run.why_not;
  const auto& commands = run.commands;
  auto& nodes = run.nodes;
  // Over UDPv4 alone (--peers): no process of the run holds a shared-memory file.
  ASSERT_TRUE(wait_for_tick(out, 20, std::chrono::seconds(120)));
  std::vector<pid_t> processes;
  for (const auto& n : nodes) {
    const auto c = children_of(n->pid());
    processes.insert(processes.end(), c.begin(), c.end());
  }
  EXPECT_EQ(processes.size(), nodes.size()) << "each node runs its one process";
  EXPECT_EQ(shm_files_of(processes), std::set<std::string>{});
  const Finished plant = nodes.front()->wait(std::chrono::seconds(240));
  ASSERT_EQ(plant.exit_code, 0) << plant.stderr_text;
  for (std::size_t i = 1; i < nodes.size(); ++i) {
    const Finished f = nodes[i]->wait(std::chrono::seconds(30));
    EXPECT_EQ(f.exit_code, 0) << commands[i][2] << commands[i][3] << ": " << f.stderr_text;
  }
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_EQ(summary["ticks_run"], summary["last_tick"]);
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet", "--no-plots"}).exit_code, 0);
  for (const std::string f : {"plant", "agent1", "agent2", "agent3", "agent4", "agent5", "agent6", "agent7", "relay1",
                              "relay2", "relay3", "relay4", "relay5", "relay6"}) {
    EXPECT_EQ(first_difference(out + "/" + f + ".csv", ref + "/" + f + ".csv"), "") << f << ".csv differs";
  }
  for (pid_t p : processes) EXPECT_FALSE(alive(p)) << p;
  EXPECT_EQ(left_behind({}, domain), std::vector<std::string>{});
  // Gathered in one folder (here they already are), the outputs give `nmg report` a run's folder.
  const Finished report = run_nmg({"report", out, "--no-plots"});
  EXPECT_EQ(report.exit_code, 0) << report.stderr_text;
  std::size_t logged = 0;
  for (const auto& e : std::filesystem::directory_iterator(out)) {
    if (e.path().filename().string().rfind("events_", 0) == 0) logged += csv_rows(e.path().string()).size();
  }
  EXPECT_GT(logged, 0u);
  EXPECT_EQ(event_rows(out).size(), logged) << "events.csv merges every process's events";
  EXPECT_TRUE(read_json(out + "/summary.json")["completed"].get<bool>()) << "the plant's run facts stay";
}

TEST(NodeRun, AnAgentWhoseNodeIsKilledIsDroppedAtOnceAndTheRunCompletes) {
  const std::string dir = fresh_dir("node_kill"), out = dir + "/out";
  const launcher::DomainLock lock = held_domain();
  NodesOnThisMachine run(kStandin, dir, out, lock.id());
  ASSERT_TRUE(run.started) << run.why_not;
  ASSERT_TRUE(wait_for_tick(out, 100, std::chrono::seconds(120)));
  // Its process ends in order on the parent-death signal: no lease runs out, and no
  // launcher reports the exit; the plant learns it from the process's own status.
  ASSERT_EQ(kill(run.node("agent3").pid(), SIGKILL), 0);
  const auto killed_at = std::chrono::steady_clock::now();
  const auto lease = std::chrono::milliseconds(load_scenario(kStandin).dds.lease_ns / 1'000'000);
  bool dropped = false;
  while (!dropped && std::chrono::steady_clock::now() - killed_at < lease) {
    for (const std::string& line : csv_rows(out + "/events_plant.jsonl")) {
      dropped = dropped || (line.find("process_dropped") != std::string::npos &&
                            line.find("agent3: it left the run") != std::string::npos);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_TRUE(dropped) << "agent3 not dropped within a lease of its node's death";
  const Finished plant = run.node("plant").wait(std::chrono::seconds(120));
  EXPECT_EQ(plant.exit_code, 0) << plant.stderr_text;
  EXPECT_TRUE(read_json(out + "/summary.json")["completed"].get<bool>());
  EXPECT_EQ(run.node("agent1").wait(std::chrono::seconds(30)).exit_code, 0);
}

// The rehearsal of docs/deployment.md with an address per process: each node in a
// network namespace of its own (the test hosts of `nmg run --hosts netns`, here
// without a launcher), 14 machines' worth of --peers. Needs root; skipped elsewhere.
TEST(NodeRun, TheNodesOfThePlanEachOnATestHostOfItsOwnMakeTheSameRun) {
  if (const std::string missing = launcher::missing_privileges(false); !missing.empty()) {
    GTEST_SKIP() << "test hosts impossible here: " << missing;
  }
  const std::string dir = fresh_dir("node_hosts"), out = dir + "/out", ref = fresh_dir("node_hosts_ref");
  const launcher::DomainLock lock = held_domain();
  const Scenario s = load_scenario(kStandin);
  const launcher::LaunchPlan plan = launcher::make_launch_plan(s);
  const launcher::TestHosts hosts(launcher::make_host_plan(plan, s, lock.id()));
  std::string hosts_yaml;
  for (const auto& h : hosts.plan().hosts) hosts_yaml += to_string(h.who) + ": " + h.address + "\n";
  const Finished printed = run_nmg({"plan", kStandin, "--hosts", write_file(dir, "hosts.yaml", hosts_yaml), "--domain",
                                    std::to_string(lock.id()), "--out", out});
  ASSERT_EQ(printed.exit_code, 0) << printed.stderr_text;
  const auto commands = printed_commands(printed.stderr_text);
  ASSERT_EQ(commands.size(), plan.size());
  // Gone before their hosts (members and locals end in reverse).
  launcher::Supervisor nodes;
  for (std::size_t i = 0; i < plan.size(); ++i) {  // `nmg plan` prints in launch plan order
    nodes.spawn(plan[i].who, commands[i], dir + "/" + to_string(plan[i].who) + ".node.txt", false,
                hosts.netns_path(plan[i].who));
  }
  std::vector<launcher::ChildExit> exits;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (nodes.any_running() && std::chrono::steady_clock::now() < deadline) {
    const auto more = nodes.reap();
    exits.insert(exits.end(), more.begin(), more.end());
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  ASSERT_FALSE(nodes.any_running()) << "the nodes did not all finish within 120 s";
  ASSERT_EQ(exits.size(), plan.size());
  for (const auto& e : exits) {
    EXPECT_TRUE(!e.signaled && e.exit_code == 0)
        << e.describe() << ": " << read_text(dir + "/" + to_string(e.who) + ".node.txt");
  }
  EXPECT_TRUE(read_json(out + "/summary.json")["completed"].get<bool>());
  ASSERT_EQ(run_nmg({"run", kStandin, "--out", ref, "--in-process", "--quiet", "--no-plots"}).exit_code, 0);
  for (const auto& e : plan) {
    const std::string f = to_string(e.who) + ".csv";
    EXPECT_EQ(first_difference(out + "/" + f, ref + "/" + f), "") << f << " differs";
  }
}

}  // namespace
}  // namespace nmg::test
