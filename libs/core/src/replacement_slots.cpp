#include "nmg/core/replacement_slots.h"

#include <algorithm>

namespace nmg {

std::optional<int> ReplacementSlots::take(ProcessId who, const std::vector<ProcessId>& running) {
  for (std::size_t k = 0; k < holder_.size(); ++k) {
    const std::size_t slot = (next_ + k) % holder_.size();
    const auto& h = holder_[slot];
    if (h && std::find(running.begin(), running.end(), *h) != running.end()) continue;
    holder_[slot] = who;
    next_ = slot + 1;
    return static_cast<int>(slot);
  }
  return std::nullopt;
}

}  // namespace nmg
