#include "host_plan.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "nmg/scenario/wiring.h"

namespace nmg::launcher {

namespace {

// RTPS port arithmetic (DDSI-RTPS 9.6.1.1): PB + DG d + d1 + PG p.
constexpr int kPortBase = 7400;
constexpr int kDomainGain = 250;
constexpr int kMetatrafficUnicastOffset = 10;
constexpr int kParticipantGain = 2;
constexpr int kLastOctet = 254;

std::string name_prefix(int domain_id) { return "nmg" + std::to_string(domain_id); }

}  // namespace

const TestHost* HostPlan::find(ProcessId who) const {
  const auto it = std::find_if(hosts.begin(), hosts.end(), [&](const TestHost& h) { return h.who == who; });
  return it == hosts.end() ? nullptr : &*it;
}

HostPlan make_host_plan(const LaunchPlan& plan, const Scenario& s, int domain_id) {
  if (static_cast<int>(plan.size()) + kFirstHostOctet > kLastOctet) {
    throw std::invalid_argument(std::to_string(plan.size()) + " processes do not fit in one /24 of test hosts");
  }
  const Wiring w = make_wiring(s);
  const std::string net = s.hosts.prefix16 + "." + std::to_string(domain_id) + ".";
  HostPlan p;
  p.domain_id = domain_id;
  p.prefix = name_prefix(domain_id);
  p.bridge = p.prefix + "br";
  p.bridge_address = net + "1";
  p.subnet = net + "0/" + std::to_string(kHostPrefixLength);
  for (std::size_t n = 0; n < plan.size(); ++n) {
    const ProcessId who = plan[n].who;
    TestHost h{who, p.prefix + "-" + to_string(who), p.prefix + "h" + std::to_string(n),
               net + std::to_string(kFirstHostOctet + static_cast<int>(n)), {w.participant_index(who)}};
    if (plan[n].restart == RestartPolicy::OnRequest) {
      for (int slot = 0; slot < Wiring::kReplacementIds; ++slot) {
        h.participant_ids.push_back(w.replacement_participant_index(slot));
      }
    }
    p.hosts.push_back(h);
  }
  return p;
}

int discovery_port(int domain_id, int participant_id) {
  return kPortBase + kDomainGain * domain_id + kMetatrafficUnicastOffset + kParticipantGain * participant_id;
}

std::vector<std::string> peer_locators(const HostPlan& p) {
  const int launcher_id = 0;  // Wiring::participant_index of the launcher
  std::vector<std::string> out{p.bridge_address + ":" + std::to_string(discovery_port(p.domain_id, launcher_id))};
  for (const TestHost& h : p.hosts) {
    for (int id : h.participant_ids) out.push_back(h.address + ":" + std::to_string(discovery_port(p.domain_id, id)));
  }
  return out;
}

const TestHost& HostPlan::at(ProcessId who) const {
  const TestHost* h = find(who);
  if (!h) throw std::invalid_argument(to_string(who) + " has no test host");
  return *h;
}

std::vector<std::string> host_arguments(const HostPlan& p, ProcessId who) {
  const TestHost& h = p.at(who);
  std::string peers;
  for (const auto& l : peer_locators(p)) peers += (peers.empty() ? "" : ",") + l;
  return {"--host-address", h.address, "--peers", peers};
}

std::optional<int> domain_of_name(const std::string& name) {
  if (name.rfind("nmg", 0) != 0) return std::nullopt;
  std::size_t end = 3;
  while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
  if (end == 3 || end - 3 > 3) return std::nullopt;
  const std::string rest = name.substr(end);
  const auto digits_after = [&](std::size_t from) {
    return rest.size() > from &&
           std::all_of(rest.begin() + static_cast<std::ptrdiff_t>(from), rest.end(),
                       [](unsigned char c) { return std::isdigit(c); });
  };
  // Only the forms make_host_plan makes: another program's nmg3-vpn is not ours to delete.
  const bool veth = !rest.empty() && rest[0] == 'h' && digits_after(1);
  const bool netns = rest == "-plant" || (rest.rfind("-agent", 0) == 0 && digits_after(6)) ||
                     (rest.rfind("-relay", 0) == 0 && digits_after(6));
  if (rest != "br" && !veth && !netns) return std::nullopt;
  return std::stoi(name.substr(3, end - 3));
}

}  // namespace nmg::launcher
