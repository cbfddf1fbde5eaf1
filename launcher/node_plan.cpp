#include "node_plan.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cctype>
#include <string_view>

#include "host_plan.h"
#include "nmg/core/input_error.h"
#include "nmg/scenario/wiring.h"

namespace nmg::launcher {

namespace {

constexpr int kMaxPort = 65535;

// Drops `flag` and the value after it.
void drop_option(std::vector<std::string>& argv, const std::string& flag) {
  const auto it = std::find(argv.begin(), argv.end(), flag);
  if (it != argv.end()) argv.erase(it, std::min(it + 2, argv.end()));
}

bool is_port(const std::string& text) {
  if (text.empty() || text.size() > 5 || !std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); })) {
    return false;
  }
  const int port = std::stoi(text);
  return port > 0 && port <= kMaxPort;
}

std::string joined_with_commas(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ",") + w;
  return out;
}

}  // namespace

std::string default_node_out_dir(int domain_id) { return "nmg-node-" + std::to_string(domain_id); }

bool is_unicast_ipv4(const std::string& text) {
  in_addr a{};
  // inet_pton takes exactly four decimal parts, each 0-255.
  if (inet_pton(AF_INET, text.c_str(), &a) != 1) return false;
  const std::uint32_t host = ntohl(a.s_addr);
  const bool any = host == 0, multicast = (host >> 28) == 0xE, broadcast = host == 0xFFFFFFFFu;
  return !any && !multicast && !broadcast;
}

std::vector<int> run_participant_ids(const Scenario& s) {
  const Wiring w = make_wiring(s);
  std::vector<int> ids;
  for (const LaunchEntry& e : make_launch_plan(s)) ids.push_back(w.participant_index(e.who));
  for (int slot = 0; slot < Wiring::kReplacementIds; ++slot) ids.push_back(w.replacement_participant_index(slot));
  return ids;
}

std::vector<std::string> node_peer_locators(const std::vector<std::string>& peers, const Scenario& s, int domain_id) {
  const std::vector<int> ids = run_participant_ids(s);
  std::vector<std::string> out;
  for (const std::string& p : peers) {
    const auto colon = p.find(':');
    const std::string address = p.substr(0, colon);
    if (!is_unicast_ipv4(address) || (colon != std::string::npos && !is_port(p.substr(colon + 1)))) {
      throw InputError("nmg node", "--peers", "'" + p + "' is neither an IPv4 address nor address:port");
    }
    if (colon != std::string::npos) {
      out.push_back(p);
      continue;
    }
    for (int id : ids) out.push_back(address + ":" + std::to_string(discovery_port(domain_id, id)));
  }
  return out;
}

std::vector<std::string> node_argv(const LaunchEntry& e, const NodeValues& v) {
  std::vector<std::string> argv = command_line(e, v.run);
  if (v.run.run_token.empty()) drop_option(argv, "--run-token");
  if (!v.address.empty()) {
    argv.insert(argv.end(), {"--host-address", v.address, "--peers", joined_with_commas(v.peer_locators)});
  }
  if (v.startup_timeout_ms) argv.insert(argv.end(), {"--startup-timeout-ms", std::to_string(*v.startup_timeout_ms)});
  return argv;
}

std::vector<std::string> node_selector(ProcessId who) {
  if (who.role == Role::Plant) return {"plant"};
  return {role_name(who.role), std::to_string(who.id)};
}

std::vector<NodeCommand> plan_node_commands(const LaunchPlan& plan, const std::map<std::string, std::string>& address_of,
                                            const PlanValues& v) {
  // Every machine of the run, once, in address order: a node's own too, for
  // the other processes on its machine.
  std::vector<std::string> machines;
  for (const auto& [name, address] : address_of) machines.push_back(address);
  std::sort(machines.begin(), machines.end());
  machines.erase(std::unique(machines.begin(), machines.end()), machines.end());
  std::vector<NodeCommand> out;
  for (const LaunchEntry& e : plan) {
    const std::string& address = address_of.at(to_string(e.who));
    std::vector<std::string> argv{v.nmg, "node"};
    const auto selector = node_selector(e.who);
    argv.insert(argv.end(), selector.begin(), selector.end());
    argv.insert(argv.end(), {"--scenario", v.scenario, "--domain", std::to_string(v.domain_id), "--address", address,
                             "--peers", joined_with_commas(machines)});
    if (!v.run_token.empty()) argv.insert(argv.end(), {"--run-token", v.run_token});
    if (!v.out.empty()) argv.insert(argv.end(), {"--out", v.out});
    out.push_back({e.who, address, argv});
  }
  return out;
}

std::string shell_quoted(const std::string& word) {
  const bool plain = !word.empty() && std::all_of(word.begin(), word.end(), [](unsigned char c) {
    return std::isalnum(c) || std::string_view("_./:,=@%+-").find(static_cast<char>(c)) != std::string_view::npos;
  });
  if (plain) return word;
  std::string out = "'";
  for (char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace nmg::launcher
