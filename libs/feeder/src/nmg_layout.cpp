#include "nmg/feeder/nmg_layout.hpp"

#include <algorithm>
#include <stdexcept>

namespace nmg::feeder {

const Microgrid& NmgLayout::microgrid(const std::string& name) const { return microgrids.at(microgrid_index(name)); }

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

std::size_t NmgLayout::microgrid_index(const std::string& name) const {
  for (std::size_t k = 0; k < microgrids.size(); ++k)
    if (microgrids[k].name == name) return k;
  throw std::out_of_range("the layout has no microgrid '" + name + "'");
}

std::vector<std::pair<std::size_t, std::size_t>> NmgLayout::communication_graph() const {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  if (communication_edges) {
    for (const auto& [a, b] : *communication_edges) out.emplace_back(microgrid_index(a), microgrid_index(b));
    return out;
  }
  for (std::size_t a = 0; a < microgrids.size(); ++a)
    for (std::size_t b = a + 1; b < microgrids.size(); ++b) {
      const std::string &ma = microgrids[a].name, &mb = microgrids[b].name;
      const bool adjacent = std::any_of(breakers.begin(), breakers.end(), [&](const InterMgBreaker& br) {
        return (br.mg_a == ma && br.mg_b == mb) || (br.mg_a == mb && br.mg_b == ma);
      });
      if (adjacent) out.emplace_back(a, b);
    }
  return out;
}

std::string NmgLayout::where(const std::string& field) const {
  const auto it = field_lines.find(field);
  return it == field_lines.end() ? field : it->second;
}

}  // namespace nmg::feeder
