#include "nmg/feeder/nmg_layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace nmg::feeder {
namespace {

// Buses "first" .. "last" of the IEEE numbering, plus extras.
std::vector<std::string> buses(int first, int last, std::vector<std::string> extra = {}) {
  std::vector<std::string> out;
  for (int b = first; b <= last; ++b) out.push_back(std::to_string(b));
  out.insert(out.end(), extra.begin(), extra.end());
  return out;
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

const Microgrid& NmgLayout::microgrid(const std::string& name) const {
  for (const Microgrid& m : microgrids)
    if (m.name == name) return m;
  throw std::out_of_range("the layout has no microgrid '" + name + "'");
}

const InterMgBreaker& NmgLayout::breaker(const std::string& name) const {
  for (const InterMgBreaker& b : breakers)
    if (b.name == name) return b;
  throw std::out_of_range("the layout has no breaker '" + name + "'");
}

const Microgrid* NmgLayout::microgrid_of_bus(const std::string& bus) const {
  for (const Microgrid& m : microgrids)
    if (std::find(m.buses.begin(), m.buses.end(), bus) != m.buses.end()) return &m;
  return nullptr;
}

NmgLayout default_nmg_layout() {
  NmgLayout l;
  // PCC: the three-phase bus of the microgrid with the smallest load-weighted mean line
  // distance to the microgrid's loads (its load centre along the feeder; docs/feeder.md).
  l.microgrids = {
      {"mg1", buses(1, 17, {"149", "9r", "34"}), "8"},
      {"mg2", buses(18, 33, {"25r", "250"}), "25"},
      {"mg3", buses(35, 51, {"135", "151"}), "47"},
      {"mg4", buses(52, 66, {"152", "61s", "610"}), "64"},
      {"mg5", join(buses(67, 75, {"160", "160r", "450"}), buses(97, 100)), "67"},
      {"mg6", buses(76, 96), "76"},
      {"mg7", buses(101, 114, {"197", "300"}), "105"},
  };
  l.breakers = {
      {"13-18", "mg1", "mg2", "13", "18", "br13-18", "l13", false},
      {"13-152", "mg1", "mg4", "13", "152", "sw2", "", false},
      {"18-135", "mg2", "mg3", "18", "135", "sw3", "", false},
      {"60-160", "mg4", "mg5", "60", "160", "sw4", "", false},
      {"72-76", "mg5", "mg6", "72", "76", "br72-76", "l73", false},
      {"97-197", "mg5", "mg7", "97", "197", "sw5", "", false},
  };
  l.ties = {{"sw7", "151", "300", false}, {"sw8", "54", "94", false}};
  l.grid_switch = "sw1";
  l.grid_switch_closed = false;
  l.substation_buses = {"150", "150r"};
  return l;
}

}  // namespace nmg::feeder
