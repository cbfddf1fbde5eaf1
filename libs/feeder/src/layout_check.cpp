#include "nmg/feeder/layout_check.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>

#include "nmg/feeder/describe_network.hpp"

namespace nmg::feeder {
namespace {

using network::to_lower;

std::string joined(const std::vector<std::string>& lines, const char* separator) {
  std::string out;
  for (const std::string& l : lines) out += (out.empty() ? "" : separator) + l;
  return out;
}

// Union-find over bus indices.
class Components {
 public:
  explicit Components(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  std::size_t find(std::size_t a) { return parent_[a] == a ? a : parent_[a] = find(parent_[a]); }
  void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

 private:
  std::vector<std::size_t> parent_;
};

class Checker {
 public:
  Checker(const network::Network& net, const NmgLayout& layout) : net_(net), layout_(layout) {
    for (std::size_t b = 0; b < net.buses.size(); ++b) bus_index_[net.buses[b].name] = b;
  }

  std::vector<LayoutProblem> run() {
    assign_buses();
    check_breakers();
    check_ties_and_grid_switch();
    check_islands();
    check_breakers_connect_all();
    check_pcc_buses();
    return std::move(problems_);
  }

 private:
  void problem(std::string field, std::string text) { problems_.push_back({std::move(field), std::move(text)}); }
  bool bus_exists(const std::string& bus) const { return bus_index_.count(bus) > 0; }
  std::string owner(const std::string& bus) const {
    const auto it = owner_.find(bus);
    return it == owner_.end() ? std::string() : it->second;
  }

  const network::Line* line(const std::string& name) const {
    for (const network::Line& l : net_.lines)
      if (l.name == to_lower(name)) return &l;
    return nullptr;
  }
  static bool joins(const network::Line& l, const std::string& a, const std::string& b) {
    return (l.from.bus == a && l.to.bus == b) || (l.from.bus == b && l.to.bus == a);
  }
  // A switch line of the feeder, or a problem naming `who` at `field`.
  const network::Line* switch_line(const std::string& field, const std::string& who, const std::string& name) {
    const network::Line* l = line(name);
    if (l == nullptr) {
      problem(field, who + ": switch line '" + name + "' is not in the feeder");
    } else if (!is_switch_line(*l)) {
      problem(field, who + ": line." + l->name + " is not a switch line");
      return nullptr;
    }
    return l;
  }

  void assign_buses() {
    std::set<std::string> names;
    for (std::size_t m = 0; m < layout_.microgrids.size(); ++m) {
      const Microgrid& mg = layout_.microgrids[m];
      const std::string field = "microgrids[" + std::to_string(m) + "]";
      if (!names.insert(mg.name).second) problem(field + ".name", "microgrid " + mg.name + ": defined twice");
      for (std::size_t k = 0; k < mg.buses.size(); ++k)
        claim(mg.buses[k], mg.name, field + ".buses[" + std::to_string(k) + "]");
    }
    for (std::size_t k = 0; k < layout_.substation_buses.size(); ++k)
      claim(layout_.substation_buses[k], kSubstation, "substation_buses[" + std::to_string(k) + "]");
    for (std::size_t k = 0; k < layout_.ties.size(); ++k) {
      const TieSwitch& t = layout_.ties[k];
      for (const std::string& end : {t.bus_a, t.bus_b})
        if (bus_exists(end + "_open")) claim(end + "_open", kDummy, "ties[" + std::to_string(k) + "]");
    }
    for (const network::Bus& b : net_.buses)
      if (owner_.count(b.name) == 0) problem("microgrids", "bus " + b.name + ": in no microgrid");
  }
  void claim(const std::string& bus, const std::string& who, const std::string& field) {
    if (!bus_exists(bus)) problem(field, describe(who) + ": bus " + bus + " is not in the feeder");
    const auto [it, fresh] = owner_.emplace(bus, who);
    if (!fresh) problem(field, "bus " + bus + ": in both " + describe(it->second) + " and " + describe(who));
  }
  static std::string describe(const std::string& owner) {
    if (owner == kSubstation) return "the substation list";
    if (owner == kDummy) return "a tie's dummy end";
    return "microgrid " + owner;
  }

  void check_breakers() {
    std::set<std::string> names;
    for (std::size_t k = 0; k < layout_.breakers.size(); ++k) {
      const InterMgBreaker& b = layout_.breakers[k];
      const std::string field = "breakers[" + std::to_string(k) + "]";
      const std::string who = "breaker " + b.name;
      if (!names.insert(b.name).second) problem(field + ".name", who + ": defined twice");
      for (const auto& [bus, mg, side] : {std::tuple(b.bus_a, b.mg_a, "a"), std::tuple(b.bus_b, b.mg_b, "b")}) {
        if (owner(bus) != mg) {
          problem(field + ".bus_" + side, who + ": bus " + bus + " is in " + describe(owner(bus)) + ", not in " + mg);
        }
      }
      if (b.mg_a == b.mg_b) problem(field + ".mg_b", who + ": joins microgrid " + b.mg_a + " to itself");
      if (b.series_on_line.empty()) {
        const network::Line* l = switch_line(field + ".switch_line", who, b.switch_line);
        if (l != nullptr && !joins(*l, b.bus_a, b.bus_b)) {
          problem(field + ".switch_line", who + ": line." + l->name + " joins " + l->from.bus + " and " + l->to.bus +
                                              ", not " + b.bus_a + " and " + b.bus_b);
        }
        if (l != nullptr) cut_lines_.insert(l);
        continue;
      }
      const network::Line* host = series_host(field, who, b.series_on_line, b.switch_line);
      if (host != nullptr && !joins(*host, b.bus_a, b.bus_b)) {
        problem(field + ".series_on_line", who + ": line." + host->name + " joins " + host->from.bus + " and " +
                                               host->to.bus + ", not " + b.bus_a + " and " + b.bus_b);
      } else if (host != nullptr) {
        cut_lines_.insert(host);
      }
    }
  }

  // The line a new switch `new_switch` goes in series with (a breaker's or the grid switch's,
  // fields under `field`), or nullptr; problems if it is missing or the new names are taken.
  const network::Line* series_host(const std::string& field, const std::string& who, const std::string& host_line,
                                   const std::string& new_switch) {
    const network::Line* host = line(host_line);
    if (host == nullptr) {
      problem(field + ".series_on_line", who + ": line '" + host_line + "' to put it in series with is not in the feeder");
    }
    if (line(new_switch) != nullptr) {
      problem(field + ".switch_line", who + ": new switch line '" + new_switch + "' exists already");
    }
    if (bus_exists(to_lower(new_switch))) {
      problem(field + ".switch_line", who + ": its new bus '" + new_switch + "' exists already");
    }
    return host;
  }

  void check_ties_and_grid_switch() {
    for (std::size_t k = 0; k < layout_.ties.size(); ++k) {
      const TieSwitch& t = layout_.ties[k];
      const std::string field = "ties[" + std::to_string(k) + "].switch_line";
      const std::string who = "tie " + t.switch_line;
      const network::Line* l = switch_line(field, who, t.switch_line);
      if (l == nullptr) continue;
      cut_lines_.insert(l);
      const bool lands = joins(*l, t.bus_a, t.bus_b) || joins(*l, t.bus_a, t.bus_b + "_open") ||
                         joins(*l, t.bus_a + "_open", t.bus_b);
      if (!lands) {
        problem(field, who + ": joins " + l->from.bus + " and " + l->to.bus + ", not " + t.bus_a + " and " + t.bus_b);
      }
    }
    const std::string who = "grid switch " + layout_.grid_switch;
    if (!layout_.grid_switch_series_on_line.empty()) {
      check_new_grid_switch(who);
      return;
    }
    const std::string field = "grid_switch.switch_line";
    const network::Line* g = switch_line(field, who, layout_.grid_switch);
    if (g == nullptr) return;
    cut_lines_.insert(g);
    const bool upstream = owner(g->from.bus) == kSubstation || owner(g->to.bus) == kSubstation;
    if (!upstream) problem(field, who + ": touches no substation bus (" + g->from.bus + ", " + g->to.bus + ")");
  }

  // A new grid switch in series with a feeder line, at that line's substation end.
  void check_new_grid_switch(const std::string& who) {
    const std::string field = "grid_switch.series_on_line";
    const network::Line* host = series_host("grid_switch", who, layout_.grid_switch_series_on_line, layout_.grid_switch);
    if (host == nullptr) return;
    cut_lines_.insert(host);
    const std::string& at = layout_.grid_switch_at_bus;
    if (host->from.bus != at && host->to.bus != at) {
      problem("grid_switch.at_bus", who + ": line." + host->name + " joins " + host->from.bus + " and " + host->to.bus +
                                        ", not bus " + at);
    } else if (owner(at) != kSubstation) {
      problem("grid_switch.at_bus", who + ": bus " + at + " is not a substation bus");
    } else if (const std::string far = host->from.bus == at ? host->to.bus : host->from.bus;
               owner(far).empty() || owner(far) == kSubstation || owner(far) == kDummy) {
      problem(field, who + ": line." + host->name + "'s other end, bus " + far + ", is in no microgrid");
    }
  }

  void check_islands() {
    Components islands(net_.buses.size());
    auto link = [&](const std::string& a, const std::string& b, const std::string& element) {
      const std::string oa = owner(a), ob = owner(b);
      const bool unassigned = oa.empty() || ob.empty();  // reported by assign_buses already
      if (oa != ob && oa != kDummy && ob != kDummy && !unassigned) {
        problem(field_of(oa), element + ": joins bus " + a + " (" + describe(oa) + ") and bus " + b + " (" + describe(ob) +
                ") with every breaker open");
        return;  // not a path inside either microgrid
      }
      islands.join(bus_index_.at(a), bus_index_.at(b));
    };
    for (const network::Line& l : net_.lines)
      if (cut_lines_.count(&l) == 0) link(l.from.bus, l.to.bus, "line." + l.name);
    for (const network::Transformer& t : net_.transformers)
      link(t.windings[0].terminal.bus, t.windings[1].terminal.bus, "transformer." + t.name);
    for (std::size_t m = 0; m < layout_.microgrids.size(); ++m) {
      const Microgrid& mg = layout_.microgrids[m];
      std::map<std::size_t, std::vector<std::string>> pieces;
      for (const std::string& bus : mg.buses)
        if (bus_exists(bus)) pieces[islands.find(bus_index_.at(bus))].push_back(bus);
      if (pieces.size() <= 1) continue;
      std::vector<std::string> listed;
      for (const auto& [root, members] : pieces) listed.push_back("{" + joined(members, " ") + "}");
      problem("microgrids[" + std::to_string(m) + "].buses", "microgrid " + mg.name + ": not one island with the breakers open, it falls apart into " +
              joined(listed, " "));
    }
  }

  void check_breakers_connect_all() {
    if (layout_.microgrids.empty()) {
      problem("microgrids", "the layout has no microgrids");
      return;
    }
    std::map<std::string, std::size_t> mg_index;
    for (const Microgrid& mg : layout_.microgrids) mg_index.emplace(mg.name, mg_index.size());
    Components joined_mgs(mg_index.size());
    for (const InterMgBreaker& b : layout_.breakers)
      if (mg_index.count(b.mg_a) > 0 && mg_index.count(b.mg_b) > 0) joined_mgs.join(mg_index[b.mg_a], mg_index[b.mg_b]);
    for (const auto& [name, k] : mg_index)
      if (joined_mgs.find(k) != joined_mgs.find(0)) {
        problem("breakers", "microgrid " + name + ": no chain of breakers reaches it from " + layout_.microgrids.front().name);
      }
  }

  void check_pcc_buses() {
    for (std::size_t m = 0; m < layout_.microgrids.size(); ++m) {
      const Microgrid& mg = layout_.microgrids[m];
      for (const std::string& p : pcc_bus_problems(net_, mg))
        problem("microgrids[" + std::to_string(m) + "].inverter.bus", "microgrid " + mg.name + ": " + p);
      check_transformer_voltage(mg, "microgrids[" + std::to_string(m) + "].inverter.transformer.hv_kv");
    }
  }

  // The slot's feeder winding must be rated at its PCC bus's voltage, else the inverter
  // forms its grid at the wrong level (a 4.16 kV default left on a 24.9 kV feeder).
  void check_transformer_voltage(const Microgrid& mg, const std::string& field) {
    const network::Bus* bus = net_.find_bus(mg.pcc_bus);
    if (bus == nullptr || bus->base_kv_ll <= 0.0) return;  // an unknown bus is reported already
    if (std::abs(mg.transformer.hv_kv / bus->base_kv_ll - 1.0) <= kVoltageMatch) return;
    std::ostringstream text;
    text << "microgrid " << mg.name << ": transformer hv_kv " << mg.transformer.hv_kv << " kV is not the "
         << bus->base_kv_ll << " kV base of its PCC bus " << mg.pcc_bus;
    problem(field, text.str());
  }
  // Within 0.1 %: the feeder's bases are the file's declared voltage bases, written as given.
  static constexpr double kVoltageMatch = 1e-3;

  // The bus list of a microgrid (by its owner name), for a problem about one of its buses.
  std::string field_of(const std::string& owner) const {
    if (owner == kSubstation) return "substation_buses";
    for (std::size_t m = 0; m < layout_.microgrids.size(); ++m)
      if (layout_.microgrids[m].name == owner) return "microgrids[" + std::to_string(m) + "].buses";
    return "microgrids";
  }

  static constexpr const char* kSubstation = "\x01substation";
  static constexpr const char* kDummy = "\x01dummy";

  const network::Network& net_;
  const NmgLayout& layout_;
  std::map<std::string, std::size_t> bus_index_;
  std::map<std::string, std::string> owner_;  // bus -> microgrid name or kSubstation / kDummy
  std::set<const network::Line*> cut_lines_;  // breakers, ties, grid switch: open for the island check
  std::vector<LayoutProblem> problems_;
};

}  // namespace

std::vector<std::string> pcc_bus_problems(const network::Network& feeder, const Microgrid& mg) {
  const std::string who = "PCC bus " + mg.pcc_bus;
  const network::Bus* bus = feeder.find_bus(mg.pcc_bus);
  if (bus == nullptr) return {who + " is not a bus of the feeder"};
  std::vector<std::string> problems;
  if (std::find(mg.buses.begin(), mg.buses.end(), mg.pcc_bus) == mg.buses.end()) {
    problems.push_back(who + " is not one of its buses");
  }
  for (int phase : {1, 2, 3})
    if (std::find(bus->nodes.begin(), bus->nodes.end(), phase) == bus->nodes.end()) {
      problems.push_back(who + " has no phase " + std::to_string(phase) + " (an inverter needs all three)");
    }
  return problems;
}

std::string LayoutProblem::where(const NmgLayout& layout) const { return layout.where(field) + ": " + text; }

std::vector<std::string> problem_lines(const NmgLayout& layout, const std::vector<LayoutProblem>& problems) {
  std::vector<std::string> out;
  for (const LayoutProblem& p : problems) out.push_back(p.where(layout));
  return out;
}

LayoutError::LayoutError(const NmgLayout& layout, std::vector<LayoutProblem> problems)
    : std::invalid_argument("the NMG layout " + (layout.source_file.empty() ? std::string() : layout.source_file + " ") +
                            "does not fit the feeder:\n  " + joined(problem_lines(layout, problems), "\n  ")),
      problems_(std::move(problems)) {}

NmgLayout lower_cased(NmgLayout layout) {
  auto lower = [](std::string& s) { s = to_lower(s); };
  for (Microgrid& mg : layout.microgrids) {
    std::for_each(mg.buses.begin(), mg.buses.end(), lower);
    lower(mg.pcc_bus);
  }
  for (InterMgBreaker& b : layout.breakers) {
    for (std::string* s : {&b.bus_a, &b.bus_b, &b.switch_line, &b.series_on_line}) lower(*s);
  }
  for (TieSwitch& t : layout.ties) {
    for (std::string* s : {&t.bus_a, &t.bus_b, &t.switch_line}) lower(*s);
  }
  lower(layout.grid_switch);
  lower(layout.grid_switch_series_on_line);
  lower(layout.grid_switch_at_bus);
  std::for_each(layout.substation_buses.begin(), layout.substation_buses.end(), lower);
  return layout;
}

std::vector<LayoutProblem> layout_problems(const network::Network& feeder, const NmgLayout& layout) {
  const NmgLayout normalized = lower_cased(layout);
  return Checker(feeder, normalized).run();
}

void check_nmg_layout(const network::Network& feeder, const NmgLayout& layout) {
  std::vector<LayoutProblem> problems = layout_problems(feeder, layout);
  if (!problems.empty()) throw LayoutError(layout, std::move(problems));
}

}  // namespace nmg::feeder
