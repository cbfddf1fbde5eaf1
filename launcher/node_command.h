#pragma once
// `nmg node`: one process of a run on its own (docs/deployment.md), for runs
// across machines. It joins the other nodes by DDS domain id, over unicast
// UDPv4 to --peers; the plant stays the time master. What the launcher of
// `nmg run` does for the whole run, a node does for its one process: its
// output folder, its run epoch, its domain's lock and shared-memory files,
// stopping it on a signal. What it cannot do: the launcher's control channel,
// scheduled kills/pauses/restarts, wire faults, secure runs, the results stage.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nmg/scenario/scenario.h"

namespace nmg::launcher {

struct NodeOptions {
  std::string process;  // plant | agent | relay
  std::optional<int> id;  // agent: IBR id, relay: breaker id
  std::string scenario_path;
  int domain_id = 0;
  std::string address;             // this machine's address (with peers)
  std::vector<std::string> peers;  // addresses or address:port (node_plan.h)
  std::string out_dir;             // "": default_node_out_dir()
  std::string run_token;           // "": none
  std::optional<std::int64_t> startup_timeout_ms;  // none: the scenario's dds.startup_timeout_ms
  std::string bin_dir;
};

// Exit code: the process's own (0 completed; 1 failed, did not find its peers
// within the start-up timeout, or stopped); InputError (exit 2) propagates.
int node_command(const NodeOptions& opt);

// InputError (exit 2) for a scenario a lone node cannot run: secure runs, scheduled process
// faults, wire faults. `nmg plan` refuses the same before it prints a command.
void refuse_what_needs_the_launcher(const Scenario& s);

}  // namespace nmg::launcher
