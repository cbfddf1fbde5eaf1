#include <gtest/gtest.h>

#include "nmg/core/periodic_schedule.h"

namespace nmg {
namespace {

// Independent statement of the rule: the m-th firing is the first tick k with
// k * Tc >= m * P, i.e. k = ceil(m * P / Tc), computed here in microseconds.
TEST(PeriodicSchedule, TcomOf1sFiresAtTheFirstTickAfterEachSecond) {
  const ControlClock clock{11'100'000};
  const PeriodicSchedule every_second(clock, kNsPerSecond);
  std::vector<Tick> expected;
  for (std::int64_t m = 0; m <= 100; ++m) expected.push_back((m * 1'000'000 + 11'099) / 11'100);
  std::vector<Tick> fired;
  for (Tick k = 0; k <= expected.back(); ++k) {
    if (every_second.fires_at(k)) fired.push_back(k);
  }
  EXPECT_EQ(fired, expected);
  EXPECT_EQ(fired[1], 91);  // 90.09 ticks per second, rounded up
  EXPECT_EQ(fired[3], 271);
}

TEST(PeriodicSchedule, PeriodEqualToTheControlPeriodFiresEveryTick) {
  const ControlClock clock{11'100'000};
  const PeriodicSchedule every_tick(clock, clock.period_ns);
  for (Tick k = 0; k < 1000; ++k) EXPECT_TRUE(every_tick.fires_at(k)) << k;
}

TEST(PeriodicSchedule, RejectsNonPositivePeriods) {
  EXPECT_THROW(PeriodicSchedule(ControlClock{11'100'000}, 0), std::invalid_argument);
}

}  // namespace
}  // namespace nmg
