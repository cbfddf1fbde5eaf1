#pragma once
// True at most once per period: for housekeeping (stop commands, liveliness)
// that must not cost a poll of every reader on each per-tick wake-up.
#include <chrono>

namespace nmg::dds {

class Every {
 public:
  explicit Every(std::chrono::steady_clock::duration period) : period_(period) {}
  bool due() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < period_) return false;
    last_ = now;
    return true;
  }

 private:
  std::chrono::steady_clock::duration period_;
  std::chrono::steady_clock::time_point last_{};
};

// How often a node polls its run-control and heartbeat readers, and so the
// longest it takes to notice a stop command or a lost peer's liveliness.
inline constexpr std::chrono::milliseconds kHousekeepingPeriod{10};

}  // namespace nmg::dds
