// The test-host plan (docs/deployment.md) of the 15-process stand-in run:
// names the kernel accepts, addresses that never collide across runs, the
// discovery locators of RTPS's port formula, and the nft text of wire faults.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <unistd.h>

#include "host_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario_loader.h"
#include "wire_rules.h"

namespace nmg::launcher {
namespace {

const std::string kStandin = std::string(NMG_SOURCE_DIR) + "/configs/standin_7mg.yaml";
constexpr std::size_t kIfNameSize = 16;  // Linux IFNAMSIZ, with the terminating NUL

Scenario standin() { return load_scenario(kStandin); }

// The stand-in scenario with `faults` laid over it.
Scenario standin_with(const std::string& faults) {
  const std::string path = ::testing::TempDir() + "nmg_host_plan_" + std::to_string(getpid()) + ".yaml";
  std::ofstream(path) << "extends: " << kStandin << "\n" << faults << "\n";
  struct Remove {
    std::string p;
    ~Remove() { std::filesystem::remove(p); }
  } remove{path};
  return load_scenario(path);
}

TEST(HostPlan, EveryProcessHasItsOwnHostWithNamesTheKernelAccepts) {
  const Scenario s = standin();
  const LaunchPlan plan = make_launch_plan(s);
  const HostPlan p = make_host_plan(plan, s, 232);  // the longest domain id
  ASSERT_EQ(p.hosts.size(), plan.size());
  std::set<std::string> names{p.bridge}, addresses{p.bridge_address};
  EXPECT_LT(p.bridge.size(), kIfNameSize);
  for (const TestHost& h : p.hosts) {
    EXPECT_LT(h.veth.size(), kIfNameSize) << h.veth;
    EXPECT_TRUE(names.insert(h.veth).second) << h.veth;
    EXPECT_TRUE(names.insert(h.netns).second) << h.netns;
    EXPECT_TRUE(addresses.insert(h.address).second) << h.address;
    EXPECT_EQ(h.address.rfind("10.213.232.", 0), 0u) << h.address;
  }
  EXPECT_EQ(p.bridge_address, "10.213.232.1");
  EXPECT_EQ(p.subnet, "10.213.232.0/24");
  EXPECT_EQ(p.find({Role::Plant, 0})->address, "10.213.232.2");
  EXPECT_EQ(p.find({Role::Agent, 3})->netns, "nmg232-agent3");
}

TEST(HostPlan, RunsOnTwoDomainsShareNoNameAndNoAddress) {
  const Scenario s = standin();
  const LaunchPlan plan = make_launch_plan(s);
  const HostPlan a = make_host_plan(plan, s, 1), b = make_host_plan(plan, s, 11);  // "nmg1" is a prefix of "nmg11"
  std::set<std::string> of_a{a.bridge, a.bridge_address};
  for (const TestHost& h : a.hosts) of_a.insert({h.netns, h.veth, h.address});
  EXPECT_EQ(of_a.count(b.bridge) + of_a.count(b.bridge_address), 0u);
  for (const TestHost& h : b.hosts) {
    EXPECT_EQ(of_a.count(h.netns) + of_a.count(h.veth) + of_a.count(h.address), 0u) << h.netns;
    EXPECT_EQ(domain_of_name(h.netns), 11);
    EXPECT_EQ(domain_of_name(h.veth), 11);
  }
  EXPECT_EQ(domain_of_name(a.bridge), 1);
}

TEST(HostPlan, OnlyTestHostNamesAreRecognized) {
  for (const char* other :
       {"eth0", "lo", "nmg", "nmgbr", "nmg12", "nmg12x", "nmg12h", "nmg1234br", "docker0", "nmg7hx", "nmg3-vpn",
        "nmg3-agent", "nmg3-relayx", "nmg3-plant2"}) {
    EXPECT_FALSE(domain_of_name(other).has_value()) << other;
  }
}

TEST(HostPlan, DiscoveryReachesEveryParticipantPortOfTheRun) {
  const Scenario s = standin();
  const HostPlan p = make_host_plan(make_launch_plan(s), s, 17);
  // DDSI-RTPS 9.6.1.1 with the default gains: 7400 + 250 * 17 + 10 + 2 * id.
  EXPECT_EQ(discovery_port(17, 0), 11660);
  EXPECT_EQ(discovery_port(17, 1), 11662);
  const auto peers = peer_locators(p);
  const std::set<std::string> unique(peers.begin(), peers.end());
  EXPECT_EQ(unique.size(), peers.size());
  EXPECT_TRUE(unique.count("10.213.17.1:11660"));  // the launcher, participant 0
  EXPECT_TRUE(unique.count("10.213.17.2:11662"));  // the plant, participant 1
  // 7 agents with their own id and 8 replacement ids, 6 relays, the plant and the launcher.
  EXPECT_EQ(peers.size(), 7u * 9u + 6u + 2u);
  const auto args = host_arguments(p, {Role::Relay, 2});
  ASSERT_EQ(args.size(), 4u);
  EXPECT_EQ(args[0], "--host-address");
  EXPECT_EQ(args[1], p.find({Role::Relay, 2})->address);
  EXPECT_EQ(std::count(args[3].begin(), args[3].end(), ','), static_cast<long>(peers.size()) - 1);
}

TEST(WireRules, LossOnAHostDropsBothWaysAndALinkOnlyToward) {
  const Scenario s = standin_with(
      "faults:\n"
      "  - {link: {host: agent3}, wire: true, loss: 0.1, at_s: 1.0, until_s: 2.0}\n"
      "  - {cut: {between: [5, 6]}, wire: true, at_s: 0.5, until_s: 3.0}\n");
  ASSERT_EQ(s.faults.wire.size(), 3u);
  EXPECT_TRUE(s.faults.links.empty()) << "a wire fault is not in the link model";
  const HostPlan p = make_host_plan(make_launch_plan(s), s, 17);
  const ProcessId a3{Role::Agent, 3}, a5{Role::Agent, 5};
  EXPECT_TRUE(wire_faults_at(s.faults.wire, a3, 999'999'999).empty());
  const auto host = wire_faults_at(s.faults.wire, a3, 1'000'000'000);
  ASSERT_EQ(host.size(), 1u);
  EXPECT_TRUE(wire_faults_at(s.faults.wire, a3, 2'000'000'000).empty());  // the window's end is exclusive
  const std::string lossy = wire_ruleset(p, host);
  EXPECT_NE(lossy.find("table inet nmg17_wire {"), std::string::npos) << lossy;
  const std::string drop10 = "numgen random mod 1000 < 100 counter drop";
  const std::size_t in = lossy.find("chain in"), out = lossy.find("chain out");
  ASSERT_NE(in, std::string::npos);
  ASSERT_NE(out, std::string::npos);
  EXPECT_NE(lossy.find(drop10, in), std::string::npos) << lossy;
  EXPECT_NE(lossy.find(drop10, out), std::string::npos) << lossy;

  const auto cut = wire_faults_at(s.faults.wire, a5, 1'000'000'000);
  ASSERT_EQ(cut.size(), 1u);
  const std::string to6 = wire_ruleset(p, cut);
  EXPECT_NE(to6.find("ip daddr " + p.find({Role::Agent, 6})->address + " counter drop\n"), std::string::npos) << to6;
  EXPECT_EQ(to6.find("numgen"), std::string::npos) << to6;
  // Nothing in force: the table is removed (declared first, so the delete never fails).
  EXPECT_EQ(wire_ruleset(p, {}), "table inet nmg17_wire\ndelete table inet nmg17_wire\n");
}

TEST(WireRules, DroppedPacketsAddUpOverEveryRule) {
  // As `nft list table` prints a table of wire_ruleset (nftables 1.0.6).
  const std::string listed =
      "table inet nmg17_wire {\n\tchain out {\n\t\ttype filter hook output priority filter; policy accept;\n"
      "\t\tnumgen random mod 1000 < 100 counter packets 12 bytes 3400 drop\n\t}\n\tchain in {\n"
      "\t\ttype filter hook input priority filter; policy accept;\n"
      "\t\tnumgen random mod 1000 < 100 counter packets 7 bytes 900 drop\n\t}\n}\n";
  EXPECT_EQ(dropped_packets(listed), 19);
  EXPECT_EQ(dropped_packets(""), 0);
}

TEST(WireRules, LatencyOnTheWireIsRefusedForLackOfNetem) {
  try {
    standin_with("faults:\n  - {link: {host: plant}, wire: true, latency_ms: 5, at_s: 1.0, until_s: 2.0}\n");
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("netem"), std::string::npos) << e.what();
  }
  EXPECT_THROW(standin_with("faults:\n  - {kill: agent2, wire: true, at_s: 1.0}\n"), InputError);
}

}  // namespace
}  // namespace nmg::launcher
