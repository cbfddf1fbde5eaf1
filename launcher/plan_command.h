#pragma once
// `nmg plan SCENARIO --hosts hosts.yaml`: the `nmg node` command to start on
// each machine of a run across machines (docs/deployment.md).
#include <optional>
#include <string>

namespace nmg::launcher {

struct PlanOptions {
  std::string scenario_path;
  std::string hosts_path;
  std::optional<int> domain_id;  // none: the scenario's dds.domain_id
  std::string out_dir;           // "": each node's default
  std::string nmg;               // the nmg executable to name in the commands
};

// Prints the commands on stdout; InputError (exit 2) for a bad scenario or hosts file.
int plan_command(const PlanOptions& opt);

}  // namespace nmg::launcher
