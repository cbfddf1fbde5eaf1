#include "plan_command.h"

#include <cstdio>
#include <filesystem>
#include <set>

#include "hosts_file.h"
#include "launch_plan.h"
#include "node_command.h"
#include "node_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/dds/writer_owner.h"
#include "nmg/models/model_checks.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::launcher {

int plan_command(const PlanOptions& opt) {
  const Scenario s = load_scenario(opt.scenario_path);
  models::check_models(s);
  refuse_what_needs_the_launcher(s);
  // Every printed command carries --peers, which sets the transports itself.
  if (!s.dds.profiles_xml.empty()) {
    throw InputError(s.source_file, "dds.profiles_xml", "the nodes' --peers set their own transports: not with profiles");
  }
  const std::optional<int> domain = opt.domain_id ? opt.domain_id : s.dds.domain_id;
  if (!domain) {
    throw InputError(opt.scenario_path, "dds.domain_id", "not set: give the run's domain with --domain");
  }
  const LaunchPlan plan = make_launch_plan(s);
  const auto address_of = load_hosts_file(opt.hosts_path, plan);
  PlanValues values;
  values.nmg = opt.nmg;
  values.scenario = std::filesystem::absolute(opt.scenario_path).lexically_normal().string();
  values.domain_id = *domain;
  // One per plan: only the run's own writers count (writer_owner.h).
  values.run_token = dds::to_hex(dds::random_run_token());
  values.out = opt.out_dir;
  const auto commands = plan_node_commands(plan, address_of, values);
  std::set<std::string> machines;
  for (const auto& c : commands) machines.insert(c.address);
  std::printf("# %s: %zu processes on %zu machines, DDS domain %d.\n"
              "# Start each command on its machine, in any order, all within dds.startup_timeout_ms of the first\n"
              "# (docs/deployment.md); the scenario (and its feeder) at %s on every machine.\n",
              s.name.c_str(), commands.size(), machines.size(), *domain, values.scenario.c_str());
  for (const auto& c : commands) {
    std::string line;
    for (const auto& w : c.argv) line += (line.empty() ? "" : " ") + shell_quoted(w);
    std::printf("# %s on %s\n%s\n", to_string(c.who).c_str(), c.address.c_str(), line.c_str());
  }
  return 0;
}

}  // namespace nmg::launcher
