#include "hosts_file.h"

#include <yaml-cpp/yaml.h>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"
#include "node_plan.h"

namespace nmg::launcher {

namespace {

std::string plan_names(const LaunchPlan& plan) {
  std::string out;
  for (const auto& e : plan) out += (out.empty() ? "" : ", ") + to_string(e.who);
  return out;
}

}  // namespace

std::map<std::string, std::string> load_hosts_file(const std::string& path, const LaunchPlan& plan) {
  const std::string text = read_input_file(path, "--hosts");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(path, "line " + std::to_string(e.mark.line + 1), "not YAML: " + e.msg);
  }
  if (!root.IsMap()) throw InputError(path, "(top level)", "expected a map of process name to IPv4 address");
  std::map<std::string, std::string> address_of;
  for (const auto& kv : root) {
    const std::string name = kv.first.as<std::string>();
    if (!find_entry(plan, name)) {
      throw InputError(path, name, "no such process in the scenario's run (it has " + plan_names(plan) + ")");
    }
    const std::string address = kv.second.IsScalar() ? kv.second.as<std::string>() : "";
    if (!is_unicast_ipv4(address)) {
      throw InputError(path, name, "'" + address + "' is not a unicast IPv4 address (a.b.c.d)");
    }
    address_of[name] = address;
  }
  for (const auto& e : plan) {
    if (!address_of.count(to_string(e.who))) {
      throw InputError(path, to_string(e.who), "missing: every process of the run needs the address of its machine");
    }
  }
  return address_of;
}

}  // namespace nmg::launcher
