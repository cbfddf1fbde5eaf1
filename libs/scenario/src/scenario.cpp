#include "nmg/scenario/scenario.h"

namespace nmg {

YamlField ModelChoice::section(const std::string& model) const {
  const auto found = sections.find(model);
  return found != sections.end() ? found->second : map[model];
}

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
