#pragma once
// hosts.yaml (docs/deployment.md): the machine of each process of a run, by
// address, for `nmg plan`. One key per process of the launch plan
// (plant, agent<i>, relay<b>), each an IPv4 address; several processes may
// share a machine.
#include <map>
#include <string>

#include "launch_plan.h"

namespace nmg::launcher {

// Process name to address. InputError naming the file and the field (the
// process name) for a missing, unknown or malformed entry.
std::map<std::string, std::string> load_hosts_file(const std::string& path, const LaunchPlan& plan);

}  // namespace nmg::launcher
