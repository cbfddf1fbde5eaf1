#pragma once
// A period that does not nest in the control period (T_com = 1 s is 90.09
// ticks of 11.1 ms) fires at the first tick at or after each multiple of the
// period: tick 0, then 91, 181, 271, ... Integer arithmetic only.
#include "nmg/core/sim_time.h"

namespace nmg {

class PeriodicSchedule {
 public:
  PeriodicSchedule(ControlClock clock, std::int64_t period_ns);

  bool fires_at(Tick k) const;
  std::int64_t period_ns() const { return period_ns_; }

 private:
  ControlClock clock_;
  std::int64_t period_ns_;
};

}  // namespace nmg
