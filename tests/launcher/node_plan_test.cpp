// Runs across real machines (docs/deployment.md): `nmg plan`'s commands for a
// hosts.yaml start every process of the launch plan once, on its machine, with
// discovery locators that reach every other process's participant port, and
// `nmg node` starts the launch plan's own command line.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include "host_plan.h"
#include "hosts_file.h"
#include "node_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/wiring.h"

namespace nmg::launcher {
namespace {

const std::string kStandin = std::string(NMG_SOURCE_DIR) + "/configs/standin_7mg.yaml";

// A hosts.yaml with `text`, removed at the end of the test.
class HostsYaml {
 public:
  explicit HostsYaml(const std::string& text)
      : path_(::testing::TempDir() + "nmg_hosts_" + std::to_string(getpid()) + "_" + std::to_string(++count_) + ".yaml") {
    std::ofstream(path_) << text;
  }
  ~HostsYaml() { std::filesystem::remove(path_); }
  const std::string& path() const { return path_; }

 private:
  static inline int count_ = 0;
  std::string path_;
};

// The plant on one machine, the agents on a second, the relays on a third.
std::string three_machines(const LaunchPlan& plan) {
  std::string text;
  for (const auto& e : plan) {
    const char* address = e.who.role == Role::Plant ? "192.168.7.10" : e.who.role == Role::Agent ? "192.168.7.11"
                                                                                                  : "192.168.7.12";
    text += to_string(e.who) + ": " + address + "\n";
  }
  return text;
}

// The value after `flag` in argv, "" if none.
std::string option(const std::vector<std::string>& argv, const std::string& flag) {
  const auto it = std::find(argv.begin(), argv.end(), flag);
  return it == argv.end() || it + 1 == argv.end() ? "" : *(it + 1);
}

std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string word;
  for (std::stringstream in(text); std::getline(in, word, sep);) out.push_back(word);
  return out;
}

// The field of the InputError that loading `text` as hosts.yaml throws, "" if none.
std::string failing_field(const std::string& text, const LaunchPlan& plan) {
  const HostsYaml f(text);
  try {
    load_hosts_file(f.path(), plan);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), f.path());
    return e.field();
  }
  return "";
}

TEST(NodePlan, EveryProcessOfTheLaunchPlanStartsOnceOnItsMachine) {
  const Scenario s = load_scenario(kStandin);
  const LaunchPlan plan = make_launch_plan(s);
  const HostsYaml hosts(three_machines(plan));
  const auto address_of = load_hosts_file(hosts.path(), plan);
  PlanValues v;
  v.scenario = "/srv/nmg/standin.yaml";
  v.domain_id = 17;
  v.run_token = "0123456789ab";
  const auto commands = plan_node_commands(plan, address_of, v);
  ASSERT_EQ(commands.size(), plan.size());
  std::set<std::string> started;
  for (const NodeCommand& c : commands) {
    ASSERT_GE(c.argv.size(), 3u);
    EXPECT_EQ(c.argv[0], "nmg");
    EXPECT_EQ(c.argv[1], "node");
    // The words that name the process read back as the plan's name: plant, agent N -> agentN.
    std::string name = c.argv[2];
    if (name != "plant") name += c.argv[3];
    EXPECT_EQ(name, to_string(c.who));
    EXPECT_TRUE(started.insert(name).second) << name << " twice";
    EXPECT_EQ(option(c.argv, "--address"), address_of.at(name)) << name;
    const auto peers = split(option(c.argv, "--peers"), ',');
    EXPECT_EQ(std::set<std::string>(peers.begin(), peers.end()),
              (std::set<std::string>{"192.168.7.10", "192.168.7.11", "192.168.7.12"}))
        << name;
    EXPECT_EQ(option(c.argv, "--domain"), "17");
    EXPECT_EQ(option(c.argv, "--scenario"), v.scenario);
    EXPECT_EQ(option(c.argv, "--run-token"), v.run_token);
  }
  for (const auto& e : plan) EXPECT_TRUE(started.count(to_string(e.who))) << to_string(e.who) << " not started";
}

TEST(NodePlan, PeersOfAnAddressReachEveryParticipantPortOnIt) {
  const Scenario s = load_scenario(kStandin);
  const Wiring w = make_wiring(s);
  const auto locators = node_peer_locators({"192.168.7.11", "10.0.0.5:7777"}, s, 17);
  const std::set<std::string> unique(locators.begin(), locators.end());
  EXPECT_EQ(unique.size(), locators.size());
  // Every process of the run and every replacement could be on the machine: 14 + 8 ports, and the one given.
  EXPECT_EQ(locators.size(), make_launch_plan(s).size() + Wiring::kReplacementIds + 1);
  for (const auto& e : make_launch_plan(s)) {
    // DDSI-RTPS 9.6.1.1, default gains: metatraffic unicast 7400 + 250 d + 10 + 2 id.
    const int port = 7400 + 250 * 17 + 10 + 2 * w.participant_index(e.who);
    EXPECT_TRUE(unique.count("192.168.7.11:" + std::to_string(port))) << to_string(e.who);
  }
  EXPECT_TRUE(unique.count("10.0.0.5:7777"));
  for (const std::string bad : {"192.168.7", "host.example", "10.0.0.5:0", "10.0.0.5:65536", "10.0.0.5:", "224.0.0.1",
                                "0.0.0.0"}) {
    EXPECT_THROW(node_peer_locators({bad}, s, 17), InputError) << bad;
  }
}

TEST(NodePlan, ANodeStartsTheLaunchPlansCommandLineWithItsAddressAndPeers) {
  const Scenario s = load_scenario(kStandin);
  const LaunchPlan plan = make_launch_plan(s);
  const LaunchEntry& agent = *find_entry(plan, "agent3");
  NodeValues v;
  v.run = {"/opt/nmg/bin", "/srv/s.yaml", "/data/out", "17", "123", "456", "0123456789ab", ""};
  const auto expected_start = command_line(agent, v.run);
  EXPECT_EQ(node_argv(agent, v), expected_start) << "no address: the launch plan's command line as it is";
  v.address = "192.168.7.11";
  v.peer_locators = {"192.168.7.10:11662", "192.168.7.11:11664"};
  v.startup_timeout_ms = 5000;
  const auto argv = node_argv(agent, v);
  ASSERT_EQ(argv.size(), expected_start.size() + 6);
  EXPECT_TRUE(std::equal(expected_start.begin(), expected_start.end(), argv.begin()));
  EXPECT_EQ(option(argv, "--host-address"), "192.168.7.11");
  EXPECT_EQ(option(argv, "--peers"), "192.168.7.10:11662,192.168.7.11:11664");
  EXPECT_EQ(option(argv, "--startup-timeout-ms"), "5000");
  v.run.run_token = "";  // a run without a token: the option goes, not an empty value
  const auto untokened = node_argv(agent, v);
  EXPECT_EQ(std::count(untokened.begin(), untokened.end(), "--run-token"), 0);
  EXPECT_EQ(untokened.size(), argv.size() - 2);
}

TEST(NodePlan, ABadHostsFileNamesTheFieldThatIsWrong) {
  const Scenario s = load_scenario(kStandin);
  const LaunchPlan plan = make_launch_plan(s);
  const std::string good = three_machines(plan);
  const auto without = [&](const std::string& line) {
    std::string t = good;
    t.erase(t.find(line), line.size() + 1);
    return t;
  };
  EXPECT_EQ(failing_field(good, plan), "");
  EXPECT_EQ(failing_field(without("agent3: 192.168.7.11"), plan), "agent3");
  EXPECT_EQ(failing_field(good + "agent9: 192.168.7.11\n", plan), "agent9");
  EXPECT_EQ(failing_field(without("relay2: 192.168.7.12") + "relay2: 192.168.7.300\n", plan), "relay2");
  EXPECT_EQ(failing_field(without("plant: 192.168.7.10") + "plant: [192.168.7.10]\n", plan), "plant");
  EXPECT_EQ(failing_field("- plant\n", plan), "(top level)");
  EXPECT_EQ(failing_field("plant: {\n", plan).rfind("line ", 0), 0u);
  try {
    load_hosts_file("/nonexistent/hosts.yaml", plan);
    ADD_FAILURE() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--hosts");
  }
}

TEST(NodePlan, WordsAreQuotedOnlyWhenTheShellWouldSplitThem) {
  EXPECT_EQ(shell_quoted("/srv/nmg/s.yaml"), "/srv/nmg/s.yaml");
  EXPECT_EQ(shell_quoted("10.0.0.1,10.0.0.2"), "10.0.0.1,10.0.0.2");
  EXPECT_EQ(shell_quoted("/my runs/s.yaml"), "'/my runs/s.yaml'");
  EXPECT_EQ(shell_quoted("it's"), "'it'\\''s'");
  EXPECT_EQ(shell_quoted(""), "''");
}

}  // namespace
}  // namespace nmg::launcher
