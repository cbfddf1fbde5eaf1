#include "nmg/results/scenario_ids.h"

namespace nmg::results {

std::string ibr_label(const IbrConfig& i) { return i.name.empty() ? "IBR" + std::to_string(i.id) : i.name; }

std::string breaker_label(const BreakerConfig& b) {
  return b.name.empty() ? "BRK" + std::to_string(b.id) : b.name;
}

}  // namespace nmg::results
