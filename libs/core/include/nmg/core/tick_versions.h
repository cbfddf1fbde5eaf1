#pragma once
// What a follower knows of the plant's reopened ticks: the final live-set
// version of each tick the plant republished with a smaller live set (a
// process dropped mid-tick; docs/protocol.md, "Reopened ticks"). A sample
// sent at tick s counts only in the final version of s: an earlier one was
// computed with the old live set and is superseded by its sender's redo.
// Reopened ticks are rare (one per unscheduled drop), so a short list.
#include <cstdint>
#include <utility>
#include <vector>

#include "nmg/core/sim_time.h"

namespace nmg {

class TickVersions {
 public:
  // A clock of tick k at this version came (clocks of one tick come in version order).
  void saw(Tick k, std::uint32_t version) {
    if (version == 0) return;
    if (!reopened_.empty() && reopened_.back().first == k) reopened_.back().second = version;
    else reopened_.emplace_back(k, version);
  }
  // The newest version seen of tick k: final once a clock of a later tick came.
  std::uint32_t of(Tick k) const {
    for (auto it = reopened_.rbegin(); it != reopened_.rend(); ++it) {
      if (it->first == k) return it->second;
    }
    return 0;
  }
  bool any() const { return !reopened_.empty(); }

 private:
  std::vector<std::pair<Tick, std::uint32_t>> reopened_;
};

}  // namespace nmg
