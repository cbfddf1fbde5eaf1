#include <gtest/gtest.h>

#include "nmg/core/replacement_slots.h"

namespace nmg {
namespace {

const ProcessId kAgent2{Role::Agent, 2}, kAgent3{Role::Agent, 3}, kAgent4{Role::Agent, 4};

TEST(ReplacementSlots, AreHandedOutRoundRobinSoAJustFreedSlotIsReusedLast) {
  ReplacementSlots slots(3);
  EXPECT_EQ(slots.take(kAgent3, {}), 0);
  // agent3's replacement died and is restarted again: slot 0 is free, but slot 1 comes first.
  EXPECT_EQ(slots.take(kAgent3, {}), 1);
  EXPECT_EQ(slots.take(kAgent3, {}), 2);
  EXPECT_EQ(slots.take(kAgent3, {}), 0);
}

TEST(ReplacementSlots, NeverGiveARunningProcesssSlotAway) {
  ReplacementSlots slots(2);
  EXPECT_EQ(slots.take(kAgent2, {}), 0);
  EXPECT_EQ(slots.take(kAgent3, {kAgent2}), 1);
  // Both holders still run: no slot for a third replacement.
  EXPECT_EQ(slots.take(kAgent4, {kAgent2, kAgent3}), std::nullopt);
  // agent2's replacement is gone: its slot is free again.
  EXPECT_EQ(slots.take(kAgent4, {kAgent3}), 0);
}

}  // namespace
}  // namespace nmg
