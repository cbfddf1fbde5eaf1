#include "nmg/scenario/scenario.h"

namespace nmg {

std::vector<std::uint16_t> Scenario::ibr_ids() const {
  std::vector<std::uint16_t> ids;
  for (const IbrConfig& i : ibrs) ids.push_back(i.id);
  return ids;
}

std::vector<std::uint16_t> Scenario::breaker_ids() const {
  std::vector<std::uint16_t> ids;
  for (const BreakerConfig& b : breakers) ids.push_back(b.id);
  return ids;
}

}  // namespace nmg
