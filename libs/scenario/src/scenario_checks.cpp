#include "nmg/scenario/scenario_checks.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "nmg/core/input_error.h"

namespace nmg {

namespace {

template <class Items, class IdOf>
void check_unique_ids(const Scenario& s, const Items& items, const std::string& field, IdOf id_of) {
  std::set<std::uint16_t> seen;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto id = id_of(items[i]);
    if (!seen.insert(id).second) {
      throw InputError(s.source_file, field + "[" + std::to_string(i) + "].id",
                       "duplicate id " + std::to_string(id));
    }
  }
}

void check_connected(const Scenario& s) {
  if (s.ibrs.size() < 2) return;
  std::map<std::uint16_t, std::vector<std::uint16_t>> adj;
  for (auto [a, b] : s.communication.edges) {
    adj[a].push_back(b);
    adj[b].push_back(a);
  }
  std::set<std::uint16_t> seen{s.ibrs.front().id};
  std::vector<std::uint16_t> todo{s.ibrs.front().id};
  while (!todo.empty()) {
    const auto v = todo.back();
    todo.pop_back();
    for (auto w : adj[v]) {
      if (seen.insert(w).second) todo.push_back(w);
    }
  }
  for (const auto& i : s.ibrs) {
    if (!seen.count(i.id)) {
      throw InputError(s.source_file, "communication",
                       "the communication graph is not connected: IBR " + std::to_string(i.id) +
                           " cannot reach IBR " + std::to_string(s.ibrs.front().id) +
                           " (phase consensus needs a connected graph, paper Sec. II-C)");
    }
  }
}

// Every process loads the profiles when it starts: a missing file must stop the run before.
void check_profiles_file(const Scenario& s) {
  const std::string& xml = s.dds.profiles_xml;
  if (xml.empty() || std::filesystem::is_regular_file(xml)) return;
  throw InputError(s.source_file, "dds.profiles_xml",
                   "file '" + xml + "' does not exist (a relative path is taken from the working folder)");
}

}  // namespace

void check_scenario(const Scenario& s) {
  const std::string& f = s.source_file;
  if (s.time.duration_ns < s.time.control_period_ns) {
    throw InputError(f, "time.duration_s", "must be at least one control period");
  }
  if (s.ibrs.empty()) throw InputError(f, "ibrs", "at least one IBR is required");
  check_unique_ids(s, s.microgrids, "microgrids", [](const MicrogridConfig& m) { return m.id; });
  check_unique_ids(s, s.ibrs, "ibrs", [](const IbrConfig& i) { return i.id; });
  check_unique_ids(s, s.breakers, "breakers", [](const BreakerConfig& b) { return b.id; });

  std::set<std::uint16_t> mgs, ibrs, relays;
  for (const auto& m : s.microgrids) mgs.insert(m.id);
  for (const auto& i : s.ibrs) ibrs.insert(i.id);
  for (const auto& b : s.breakers) relays.insert(b.id);

  for (std::size_t k = 0; k < s.ibrs.size(); ++k) {
    if (!mgs.count(s.ibrs[k].mg)) {
      throw InputError(f, "ibrs[" + std::to_string(k) + "].mg", "unknown microgrid " + std::to_string(s.ibrs[k].mg));
    }
  }
  for (const auto& m : s.microgrids) {
    if (std::none_of(s.ibrs.begin(), s.ibrs.end(), [&](const IbrConfig& i) { return i.mg == m.id; })) {
      throw InputError(f, "microgrids", "microgrid " + std::to_string(m.id) + " has no IBR to form its grid");
    }
  }
  for (std::size_t k = 0; k < s.breakers.size(); ++k) {
    const auto& b = s.breakers[k];
    const std::string at = "breakers[" + std::to_string(k) + "]";
    if (!mgs.count(b.mg_a)) throw InputError(f, at + ".mg_a", "unknown microgrid " + std::to_string(b.mg_a));
    if (!mgs.count(b.mg_b)) throw InputError(f, at + ".mg_b", "unknown microgrid " + std::to_string(b.mg_b));
    if (b.mg_a == b.mg_b) throw InputError(f, at, "mg_a and mg_b must differ");
  }
  std::set<std::pair<std::uint16_t, std::uint16_t>> edges;
  for (std::size_t k = 0; k < s.communication.edges.size(); ++k) {
    auto [a, b] = s.communication.edges[k];
    const std::string at = "communication.edges[" + std::to_string(k) + "]";
    if (!ibrs.count(a) || !ibrs.count(b)) throw InputError(f, at, "names an unknown IBR");
    if (a == b) throw InputError(f, at, "an IBR cannot be its own neighbour");
    edges.insert({std::min(a, b), std::max(a, b)});
  }
  check_connected(s);
  for (std::size_t k = 0; k < s.communication.links.size(); ++k) {
    const auto& l = s.communication.links[k];
    const std::string at = "communication.links[" + std::to_string(k) + "]";
    if (!ibrs.count(l.from_ibr)) throw InputError(f, at + ".from", "unknown IBR " + std::to_string(l.from_ibr));
    if (l.to_ibr) {
      if (!ibrs.count(l.to_ibr)) throw InputError(f, at + ".to", "unknown IBR " + std::to_string(l.to_ibr));
      if (!edges.count({std::min(l.from_ibr, l.to_ibr), std::max(l.from_ibr, l.to_ibr)})) {
        throw InputError(f, at, "IBRs " + std::to_string(l.from_ibr) + " and " + std::to_string(l.to_ibr) +
                                    " are not communication neighbours");
      }
    } else if (!relays.count(l.to_relay)) {
      throw InputError(f, at + ".to_relay", "unknown breaker " + std::to_string(l.to_relay));
    }
  }
  check_profiles_file(s);
}

}  // namespace nmg
