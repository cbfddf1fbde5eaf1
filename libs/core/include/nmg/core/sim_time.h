#pragma once
// Simulated time is integer nanoseconds and integer control ticks in every
// process, so that every schedule rounds the same way everywhere.
#include <cstdint>

namespace nmg {

using Tick = std::int64_t;
using SimTimeNs = std::int64_t;

inline constexpr std::int64_t kNsPerSecond = 1'000'000'000;
inline constexpr std::int64_t kNsPerMilli = 1'000'000;
inline constexpr std::int64_t kNsPerMicro = 1'000;

// Floor and ceiling division for a positive divisor, correct for negative numerators.
constexpr std::int64_t floor_div(std::int64_t num, std::int64_t den) {
  const std::int64_t q = num / den;
  return (num % den != 0 && num < 0) ? q - 1 : q;
}
constexpr std::int64_t ceil_div(std::int64_t num, std::int64_t den) { return -floor_div(-num, den); }

// The control tick grid of the plant (the time master): tick k is at k * period.
struct ControlClock {
  std::int64_t period_ns = 0;  // no default: the scenario's time.control_period_ms

  constexpr SimTimeNs time_of(Tick k) const { return k * period_ns; }
  // First tick at or after simulated time t.
  constexpr Tick first_tick_at_or_after(SimTimeNs t) const { return ceil_div(t, period_ns); }
  constexpr double seconds_of(Tick k) const {
    return static_cast<double>(time_of(k)) / static_cast<double>(kNsPerSecond);
  }
};

}  // namespace nmg
