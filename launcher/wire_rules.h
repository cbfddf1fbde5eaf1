#pragma once
// Loss and cuts on the wire between test hosts (docs/deployment.md) as
// nftables text: one table per host, in the host's own namespace, rewritten
// whole in one transaction whenever the faults in force there change. Pure.
#include <string>
#include <vector>

#include "host_plan.h"

namespace nmg::launcher {

// Loss is drawn as `numgen random mod kLossResolution < n`: 0.1 % steps.
constexpr int kLossResolution = 1000;

// The table's name: the run's prefix, so it is recognizably the run's.
std::string wire_table(const HostPlan& p);

// The wire faults of `all` whose host is `who` and whose window holds t.
std::vector<WireFaultConfig> wire_faults_at(const std::vector<WireFaultConfig>& all, ProcessId who, SimTimeNs t);

// Packets dropped so far by the rules of `nft list table` output (each rule
// counts what it drops).
long dropped_packets(const std::string& nft_list_text);

// `nft -f` input that replaces the host's table by one with a drop rule per
// fault in `active` (all of one host), or removes it when there is none.
std::string wire_ruleset(const HostPlan& p, const std::vector<WireFaultConfig>& active);

}  // namespace nmg::launcher
