#include "nmg/core/periodic_schedule.h"

#include <stdexcept>

namespace nmg {

PeriodicSchedule::PeriodicSchedule(ControlClock clock, std::int64_t period_ns)
    : clock_(clock), period_ns_(period_ns) {
  if (period_ns_ <= 0 || clock_.period_ns <= 0) {
    throw std::invalid_argument("PeriodicSchedule: periods must be positive");
  }
}

bool PeriodicSchedule::fires_at(Tick k) const {
  if (k < 0) return false;
  if (k == 0) return true;
  // Fires when (k-1)*Tc < m*P <= k*Tc for some integer m.
  return floor_div(clock_.time_of(k), period_ns_) > floor_div(clock_.time_of(k - 1), period_ns_);
}

}  // namespace nmg
