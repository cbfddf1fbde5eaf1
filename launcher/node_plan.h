#pragma once
// Real machines (docs/deployment.md): one process of a run started on its own
// by `nmg node`, and the `nmg node` command of every process that `nmg plan`
// prints for a hosts.yaml. Pure, like the launch plan it is built on: the
// same entries and arguments as `nmg run` starts, plus what a lone node needs
// for DDS across machines (its address and unicast peers, as on test hosts).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "launch_plan.h"
#include "nmg/scenario/scenario.h"

namespace nmg::launcher {

// Where a node's outputs go without --out: the nodes of one run on one machine share it.
std::string default_node_out_dir(int domain_id);

// A dotted-quad IPv4 address a participant can bind to (not 0.0.0.0, not multicast).
bool is_unicast_ipv4(const std::string& text);

// Every participant id a process of the run may take: each process's own and
// the replacements' (Wiring). The launcher's is not among them: no launcher
// runs beside lone nodes.
std::vector<int> run_participant_ids(const Scenario& s);

// The discovery locators ("address:port") of --peers: an address stands for
// every participant id of the run at that address, "address:port" for itself.
// InputError (field --peers) for anything else.
std::vector<std::string> node_peer_locators(const std::vector<std::string>& peers, const Scenario& s, int domain_id);

// What `nmg node` starts, beyond the launch plan's values.
struct NodeValues {
  RunValues run;                       // run_token "": the run has none (every writer counts, writer_owner.h)
  std::string address;                 // "": this machine only, as `nmg run` (loopback and shared memory)
  std::vector<std::string> peer_locators;  // with an address: node_peer_locators()
  std::optional<std::int64_t> startup_timeout_ms;  // none: the scenario's dds.startup_timeout_ms
};

// argv of the entry's process started by `nmg node`: command_line() of the
// launch plan, without the arguments a lone node has no value for, and with
// its address and peers (the test hosts' --host-address and --peers).
std::vector<std::string> node_argv(const LaunchEntry& e, const NodeValues& v);

// The words after `nmg node` that name the entry's process: plant, agent N, relay B.
std::vector<std::string> node_selector(ProcessId who);

// `nmg plan`: the `nmg node` command of every process of the plan, in plan order.
struct PlanValues {
  std::string nmg = "nmg";  // the nmg executable on each machine
  std::string scenario;     // the scenario file's path on each machine
  int domain_id = 0;
  std::string run_token;    // "": none
  std::string out;          // "": each node's default_node_out_dir()
};
struct NodeCommand {
  ProcessId who;
  std::string address;
  std::vector<std::string> argv;
};
// `address_of`: every process name of the plan to its machine's address (hosts_file.h).
std::vector<NodeCommand> plan_node_commands(const LaunchPlan& plan, const std::map<std::string, std::string>& address_of,
                                            const PlanValues& v);

// A word as a POSIX shell reads it back: as is when plain, else in single quotes.
std::string shell_quoted(const std::string& word);

}  // namespace nmg::launcher
