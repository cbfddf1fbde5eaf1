#include "launch_plan.h"

#include <algorithm>
#include <utility>

namespace nmg::launcher {

namespace {

const RunValues kPlaceholders{};

LaunchEntry entry(ProcessId who, std::string executable, RestartPolicy restart, bool secure) {
  const RunValues& p = kPlaceholders;
  LaunchEntry e{who, std::move(executable),
                {"--scenario", p.scenario, "--out", p.out, "--domain", p.domain, "--run-epoch-ns", p.run_epoch_ns,
                 "--parent-pid", p.parent_pid, "--run-token", p.run_token},
                restart};
  if (who.role != Role::Plant) e.arguments.insert(e.arguments.end(), {"--id", std::to_string(who.id)});
  if (secure) e.arguments.insert(e.arguments.end(), {"--security-dir", p.security_dir});
  return e;
}

}  // namespace

std::string to_string(RestartPolicy p) { return p == RestartPolicy::OnRequest ? "on_request" : "never"; }

LaunchPlan make_launch_plan(const Scenario& s) {
  const bool secure = s.security.enabled;
  LaunchPlan plan{entry({Role::Plant, 0}, "plant", RestartPolicy::Never, secure)};
  for (const auto& i : s.ibrs) plan.push_back(entry({Role::Agent, i.id}, "ibr_agent", RestartPolicy::OnRequest, secure));
  for (const auto& b : s.breakers) {
    plan.push_back(entry({Role::Relay, b.id}, "breaker_relay", RestartPolicy::Never, secure));
  }
  return plan;
}

const LaunchEntry* find_entry(const LaunchPlan& plan, const std::string& name) {
  const auto it = std::find_if(plan.begin(), plan.end(), [&](const LaunchEntry& e) { return to_string(e.who) == name; });
  return it == plan.end() ? nullptr : &*it;
}

std::vector<std::string> command_line(const LaunchEntry& e, const RunValues& v) {
  const std::pair<const std::string&, const std::string&> values[] = {
      {kPlaceholders.scenario, v.scenario},         {kPlaceholders.out, v.out},
      {kPlaceholders.domain, v.domain},             {kPlaceholders.run_epoch_ns, v.run_epoch_ns},
      {kPlaceholders.parent_pid, v.parent_pid},     {kPlaceholders.run_token, v.run_token},
      {kPlaceholders.security_dir, v.security_dir}};
  std::vector<std::string> argv{v.bin_dir + "/" + e.executable};
  for (const auto& a : e.arguments) {
    const auto hit = std::find_if(std::begin(values), std::end(values), [&](const auto& kv) { return kv.first == a; });
    argv.push_back(hit == std::end(values) ? a : hit->second);
  }
  return argv;
}

std::vector<std::string> replacement_arguments(const std::string& participant_id) {
  return {"--restarted", "--participant-id", participant_id};
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace nmg::launcher
