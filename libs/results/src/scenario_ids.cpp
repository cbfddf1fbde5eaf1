#include "nmg/results/scenario_ids.h"

namespace nmg::results {

std::vector<std::uint16_t> ibr_ids(const Scenario& s) {
  std::vector<std::uint16_t> ids;
  for (const IbrConfig& i : s.ibrs) ids.push_back(i.id);
  return ids;
}

std::vector<std::uint16_t> breaker_ids(const Scenario& s) {
  std::vector<std::uint16_t> ids;
  for (const BreakerConfig& b : s.breakers) ids.push_back(b.id);
  return ids;
}

std::string ibr_label(const IbrConfig& i) { return i.name.empty() ? "IBR" + std::to_string(i.id) : i.name; }

std::string breaker_label(const BreakerConfig& b) {
  return b.name.empty() ? "BRK" + std::to_string(b.id) : b.name;
}

}  // namespace nmg::results
