#include "nmg/scenario/wiring.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace nmg {

namespace {

std::uint16_t mg_of(const Scenario& s, std::uint16_t ibr) {
  for (const auto& i : s.ibrs) {
    if (i.id == ibr) return i.mg;
  }
  return 0;
}

}  // namespace

Wiring make_wiring(const Scenario& s) {
  Wiring w;
  w.scenario = &s;
  for (const auto& i : s.ibrs) w.all_agents |= id_bit(i.id);
  for (const auto& b : s.breakers) w.all_relays |= id_bit(b.id);
  return w;
}

std::vector<std::uint16_t> Wiring::comm_neighbours(std::uint16_t ibr) const {
  std::vector<std::uint16_t> out;
  for (auto [a, b] : scenario->communication.edges) {
    if (a == ibr) out.push_back(b);
    if (b == ibr) out.push_back(a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::uint16_t> Wiring::physical_neighbours(std::uint16_t ibr) const {
  const auto mg = mg_of(*scenario, ibr);
  std::vector<std::uint16_t> mgs{mg};
  for (const auto& b : scenario->breakers) {
    if (b.mg_a == mg) mgs.push_back(b.mg_b);
    if (b.mg_b == mg) mgs.push_back(b.mg_a);
  }
  std::vector<std::uint16_t> out;
  for (const auto& i : scenario->ibrs) {
    if (i.id != ibr && std::find(mgs.begin(), mgs.end(), i.mg) != mgs.end()) out.push_back(i.id);
  }
  return out;
}

std::vector<std::uint16_t> Wiring::relay_inputs(std::uint16_t breaker) const {
  std::vector<std::uint16_t> out;
  for (const auto& b : scenario->breakers) {
    if (b.id != breaker) continue;
    for (const auto& i : scenario->ibrs) {
      if (i.mg == b.mg_a || i.mg == b.mg_b) out.push_back(i.id);
    }
  }
  return out;
}

std::vector<std::uint16_t> Wiring::relays_reading(std::uint16_t ibr) const {
  std::vector<std::uint16_t> out;
  for (const auto& b : scenario->breakers) {
    const auto ins = relay_inputs(b.id);
    if (std::find(ins.begin(), ins.end(), ibr) != ins.end()) out.push_back(b.id);
  }
  return out;
}

int Wiring::participant_index(ProcessId p) const {
  const auto& ibrs = scenario->ibrs;
  const auto& brks = scenario->breakers;
  switch (p.role) {
    case Role::Launcher: return 0;
    case Role::Plant: return 1;
    case Role::Agent:
      for (std::size_t i = 0; i < ibrs.size(); ++i) {
        if (ibrs[i].id == p.id) return 2 + static_cast<int>(i);
      }
      break;
    case Role::Relay:
      for (std::size_t b = 0; b < brks.size(); ++b) {
        if (brks[b].id == p.id) return 2 + static_cast<int>(ibrs.size() + b);
      }
      break;
  }
  return -1;
}

int Wiring::participant_count() const { return 2 + static_cast<int>(scenario->ibrs.size() + scenario->breakers.size()); }

int Wiring::replacement_participant_index(int slot) const {
  if (slot < 0 || slot >= kReplacementIds) throw std::out_of_range("replacement slot " + std::to_string(slot));
  return participant_count() + slot;
}

LinkModel make_link_model(const Scenario& s) {
  LinkModel m(s.seed, s.clock(), s.communication.default_agent_link);
  // Relay links have their own default; set it on every agent -> relay pair.
  const Wiring w = make_wiring(s);
  for (const auto& b : s.breakers) {
    for (auto ibr : w.relay_inputs(b.id)) {
      m.set_link({Role::Agent, ibr}, {Role::Relay, b.id}, s.communication.default_relay_link);
    }
  }
  for (const auto& l : s.communication.links) {
    const ProcessId to = l.to_ibr ? ProcessId{Role::Agent, l.to_ibr} : ProcessId{Role::Relay, l.to_relay};
    m.set_link({Role::Agent, l.from_ibr}, to, l.params);
  }
  // Scheduled link faults on top: each one's window on every link it names.
  for (const LinkFaultConfig& f : s.faults.links) {
    const ProcessId from{Role::Agent, f.from_ibr};
    std::vector<ProcessId> targets;
    if (f.to) targets.push_back(*f.to);
    else {
      for (auto j : w.comm_neighbours(f.from_ibr)) targets.push_back({Role::Agent, j});
      for (auto b : w.relays_reading(f.from_ibr)) targets.push_back({Role::Relay, b});
    }
    for (const ProcessId& to : targets) {
      LinkParams p = m.params(from, to);
      if (f.cut) p.outages.push_back(f.change.window);
      else p.changes.push_back(f.change);
      m.set_link(from, to, std::move(p));
    }
  }
  return m;
}

}  // namespace nmg
