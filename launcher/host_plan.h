#pragma once
// Test hosts on one machine (docs/deployment.md), as data: every process of
// a launch plan in a network namespace of its own, joined by a bridge over
// veth pairs, with names and addresses derived from the run's DDS domain id
// so that two runs never collide. Pure: what the launcher creates, not the
// creating (test_hosts.h).
#include <optional>
#include <string>
#include <vector>

#include "launch_plan.h"
#include "nmg/scenario/scenario.h"

namespace nmg::launcher {

struct TestHost {
  ProcessId who;
  std::string netns;    // nmg<d>-<name>: its namespace
  std::string veth;     // nmg<d>h<n>: the bridge's end of its veth pair (the host's end is eth0 inside)
  std::string address;  // <prefix16>.<d>.<n + 2>
  std::vector<int> participant_ids;  // its own; an agent's host also the replacement ids (a restart runs there)
};

struct HostPlan {
  int domain_id = 0;
  std::string prefix;          // nmg<d>: every name of the run starts with it
  std::string bridge;          // nmg<d>br
  std::string bridge_address;  // <prefix16>.<d>.1: the launcher's, in the machine's own namespace
  std::string subnet;          // <prefix16>.<d>.0/24
  std::vector<TestHost> hosts;  // launch plan order

  const TestHost* find(ProcessId who) const;
  // The host of `who`; std::invalid_argument if it has none.
  const TestHost& at(ProcessId who) const;
};

// Subnet prefix length and the first host's last octet (.1 is the bridge).
constexpr int kHostPrefixLength = 24;
constexpr int kFirstHostOctet = 2;

HostPlan make_host_plan(const LaunchPlan& plan, const Scenario& s, int domain_id);

// RTPS's metatraffic unicast port: 7400 + 250 d + 10 + 2 p.
int discovery_port(int domain_id, int participant_id);

// Where each participant's discovery sends: "address:port" for every
// participant id of every host, and the launcher's on the bridge address.
std::vector<std::string> peer_locators(const HostPlan& p);

// What a process on a test host takes after its launch plan arguments.
std::vector<std::string> host_arguments(const HostPlan& p, ProcessId who);

// The domain id in a namespace or link name of a run's test hosts
// (nmg<d>br, nmg<d>h<n>, nmg<d>-<name>), else none.
std::optional<int> domain_of_name(const std::string& name);

}  // namespace nmg::launcher
