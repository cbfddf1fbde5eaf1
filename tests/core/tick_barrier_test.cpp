#include <gtest/gtest.h>

#include "nmg/core/tick_barrier.h"

namespace nmg {
namespace {

TEST(TickBarrier, CompletesOnlyWhenEveryExpectedProcessAnsweredThisTick) {
  TickBarrier b;
  b.begin(5, id_bit(1) | id_bit(2), id_bit(1));
  b.answered({Role::Agent, 1}, 5);
  b.answered({Role::Agent, 2}, 4);  // an answer for another tick does not count
  b.answered({Role::Relay, 1}, 5);
  EXPECT_FALSE(b.complete());
  EXPECT_EQ(b.waiting_agents(), id_bit(2));
  b.answered({Role::Agent, 2}, 5);
  EXPECT_TRUE(b.complete());
}

TEST(TickBarrier, ADroppedProcessIsNoLongerWaitedFor) {
  TickBarrier b;
  b.begin(0, id_bit(3), 0);
  b.drop({Role::Agent, 3});
  EXPECT_TRUE(b.complete());
}

}  // namespace
}  // namespace nmg
