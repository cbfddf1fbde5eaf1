#pragma once
// Least privilege per process in a secure run (docs/security.md): the exact
// topics each process writes and reads, derived from the scenario like the
// nodes derive their endpoints. Pure: the permissions documents are made from
// it (security_documents.h). A topic a node opens and its grant lacks stops a
// secure run at start (the endpoint cannot be created), so the secure run
// tests check it against the nodes.
#include <string>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/scenario/scenario.h"

namespace nmg::dds {

struct TopicGrant {
  std::vector<std::string> publish;    // sorted, no duplicates
  std::vector<std::string> subscribe;  // sorted, no duplicates
};

// Agent i: writes its own command, consensus and sync topics; reads its
// measurement, its communication neighbours' consensus and its physical
// neighbours' sync. Relay b: writes its breaker's command; reads the clock and
// the sync of the IBRs on its breaker's two sides. Plant: the only writer of
// the clock, the measurements and the breaker status; reads every command.
// Launcher: writes the run control. Every process writes its process status
// and heartbeat (shared topics, one sample instance per process).
TopicGrant topic_grant(const Scenario& s, ProcessId who);

// The processes of a run that hold an identity: the launcher, the plant, the
// agents and the relays, in that order.
std::vector<ProcessId> run_members(const Scenario& s);

}  // namespace nmg::dds
