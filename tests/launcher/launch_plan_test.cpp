// The launch plan against the scenario it comes from: one plant, one agent
// per IBR, one relay per breaker, and only the agents restartable.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "launch_plan.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::launcher {
namespace {

std::set<std::string> names_of(const LaunchPlan& plan) {
  std::set<std::string> names;
  for (const auto& e : plan) names.insert(to_string(e.who));
  return names;
}

// The value after `flag` in the entry's arguments, "" if it has none.
std::string value_of(const LaunchEntry& e, const std::string& flag) {
  const auto it = std::find(e.arguments.begin(), e.arguments.end(), flag);
  return it == e.arguments.end() || it + 1 == e.arguments.end() ? "" : *(it + 1);
}

void expect_plan_follows_scenario(const std::string& config) {
  const Scenario s = load_scenario(std::string(NMG_SOURCE_DIR) + "/" + config);
  const LaunchPlan plan = make_launch_plan(s);
  ASSERT_EQ(plan.size(), 1 + s.ibrs.size() + s.breakers.size());
  EXPECT_EQ(names_of(plan).size(), plan.size()) << "two entries share a name";

  const LaunchEntry* plant = find_entry(plan, "plant");
  ASSERT_NE(plant, nullptr);
  EXPECT_EQ(plant->executable, "plant");
  EXPECT_EQ(value_of(*plant, "--id"), "");
  for (const auto& i : s.ibrs) {
    const LaunchEntry* e = find_entry(plan, "agent" + std::to_string(i.id));
    ASSERT_NE(e, nullptr) << "IBR " << i.id;
    EXPECT_EQ(e->executable, "ibr_agent");
    EXPECT_EQ(value_of(*e, "--id"), std::to_string(i.id));
  }
  for (const auto& b : s.breakers) {
    const LaunchEntry* e = find_entry(plan, "relay" + std::to_string(b.id));
    ASSERT_NE(e, nullptr) << "breaker " << b.id;
    EXPECT_EQ(e->executable, "breaker_relay");
    EXPECT_EQ(value_of(*e, "--id"), std::to_string(b.id));
  }
  for (const auto& e : plan) {
    // Scheduled `restart:` faults and `nmg fault DIR restart` exist for agents only (docs/faults.md).
    EXPECT_EQ(e.restart == RestartPolicy::OnRequest, e.who.role == Role::Agent) << to_string(e.who);
    EXPECT_EQ(value_of(e, "--domain"), "<domain>") << to_string(e.who);
  }
}

// Both scenarios are the paper's 7 microgrids: 7 IBRs and the 6 breakers between them, 14
// children (15 processes with the launcher).
TEST(LaunchPlan, FollowsTheMainScenario) {
  expect_plan_follows_scenario("configs/ieee123_nmg7.yaml");
  EXPECT_EQ(make_launch_plan(load_scenario(NMG_SOURCE_DIR "/configs/ieee123_nmg7.yaml")).size(), 14u);
}

TEST(LaunchPlan, FollowsTheStandInScenario) {
  expect_plan_follows_scenario("configs/standin_7mg.yaml");
  EXPECT_EQ(make_launch_plan(load_scenario(NMG_SOURCE_DIR "/configs/standin_7mg.yaml")).size(), 14u);
}

TEST(LaunchPlan, CommandLineFillsInTheRunValues) {
  const LaunchEntry e{{Role::Agent, 3}, "ibr_agent", {"--domain", "<domain>", "--out", "<out>", "--id", "3"},
                      RestartPolicy::OnRequest};
  RunValues v;
  v.bin_dir = "/bin-dir";
  v.domain = "17";
  v.out = "/o";
  const std::vector<std::string> want{"/bin-dir/ibr_agent", "--domain", "17", "--out", "/o", "--id", "3"};
  EXPECT_EQ(command_line(e, v), want);
  EXPECT_EQ(joined(command_line(e, RunValues{})), "<bin>/ibr_agent --domain <domain> --out <out> --id 3");
}

}  // namespace
}  // namespace nmg::launcher
