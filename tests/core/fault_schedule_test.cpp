// The schedule every process reads: who is out of the run at which tick, and
// the orders of faults that cannot happen.
#include <gtest/gtest.h>

#include <stdexcept>

#include "nmg/core/fault_schedule.h"

namespace nmg {
namespace {

const ProcessId kAgent3{Role::Agent, 3}, kAgent4{Role::Agent, 4}, kRelay2{Role::Relay, 2};

TEST(FaultSchedule, AKilledAgentIsOutFromItsKillUntilItsRestart) {
  const FaultSchedule f({{ProcessFaultKind::Restart, kAgent3, 300, 0}, {ProcessFaultKind::Kill, kAgent3, 100, 0}});
  EXPECT_FALSE(f.out_at(kAgent3, 99));
  EXPECT_TRUE(f.out_at(kAgent3, 100));
  EXPECT_TRUE(f.out_at(kAgent3, 299));
  EXPECT_FALSE(f.out_at(kAgent3, 300));
  EXPECT_FALSE(f.out_at(kAgent4, 150));
  EXPECT_EQ(f.leaves_at(kAgent3, 100), ProcessFaultKind::Kill);
  EXPECT_EQ(f.leaves_at(kAgent3, 101), std::nullopt);
  EXPECT_EQ(f.returns_after(kAgent3, 150), 300);
  EXPECT_TRUE(f.restarts_after(kAgent3, 150));
  EXPECT_FALSE(f.restarts_after(kAgent3, 300));
}

TEST(FaultSchedule, AKillWithoutRestartIsForeverAndAPauseEndsAtItsResume) {
  const FaultSchedule f({{ProcessFaultKind::Kill, kRelay2, 50, 0}, {ProcessFaultKind::Pause, kAgent4, 10, 20}});
  EXPECT_TRUE(f.out_at(kRelay2, 1'000'000));
  EXPECT_EQ(f.returns_after(kRelay2, 60), std::nullopt);
  EXPECT_TRUE(f.out_at(kAgent4, 10));
  EXPECT_TRUE(f.out_at(kAgent4, 19));
  EXPECT_FALSE(f.out_at(kAgent4, 20));
  EXPECT_EQ(f.leaves_at(kAgent4, 10), ProcessFaultKind::Pause);
  EXPECT_EQ(f.returns_after(kAgent4, 12), 20);
}

TEST(FaultSchedule, ImpossibleOrdersAreRejected) {
  using K = ProcessFaultKind;
  EXPECT_THROW(FaultSchedule({{K::Restart, kAgent3, 10, 0}}), std::invalid_argument);             // no kill
  EXPECT_THROW(FaultSchedule({{K::Kill, kAgent3, 10, 0}, {K::Kill, kAgent3, 20, 0}}), std::invalid_argument);
  EXPECT_THROW(FaultSchedule({{K::Pause, kAgent3, 10, 10}}), std::invalid_argument);              // empty pause
  EXPECT_THROW(FaultSchedule({{K::Pause, kAgent3, 10, 30}, {K::Kill, kAgent3, 20, 0}}), std::invalid_argument);
  EXPECT_THROW(FaultSchedule({{K::Kill, kAgent3, 0, 0}}), std::invalid_argument);                 // before tick 1
  EXPECT_NO_THROW(FaultSchedule({{K::Kill, kAgent3, 10, 0}, {K::Restart, kAgent3, 11, 0}, {K::Kill, kAgent3, 20, 0}}));
}

}  // namespace
}  // namespace nmg
