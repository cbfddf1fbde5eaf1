#pragma once
// Integer simulated time and the few unit helpers the control laws share.
// Time is integer nanoseconds, as in every sample, so that dwell timers and
// sample ages compare exactly in every process.
#include <cstdint>
#include <numbers>

namespace nmg::control {

using Nanoseconds = std::int64_t;
using MgId = std::uint16_t;  // one IBR per MG: the IBR id is the MG id, from 1

inline constexpr Nanoseconds kNsPerSecond = 1'000'000'000;
inline constexpr Nanoseconds kNsPerMilli = 1'000'000;

constexpr double to_seconds(Nanoseconds t) {
  return static_cast<double>(t) / static_cast<double>(kNsPerSecond);
}

constexpr double degrees_to_radians(double deg) { return deg * std::numbers::pi / 180.0; }

}  // namespace nmg::control
