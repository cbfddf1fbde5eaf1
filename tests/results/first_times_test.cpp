#include <gtest/gtest.h>

#include "nmg/results/first_times.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

// Rows at t = 0, 0.5, 1.0, 1.5, 2.0, 2.5 s.
TEST(FirstTimes, BreakerCloseTimeIsTheFirstRowWithItsBitSet) {
  const Table plant = series({"breakers_closed_mask"}, {{0}, {1}, {1}, {3}, {2}, {3}});
  const TimeById t = breaker_close_times(plant, {1, 2, 3});
  EXPECT_EQ(t.at(1), 0.5);  // bit 0 first set in row 1
  EXPECT_EQ(t.at(2), 1.5);  // bit 1 first set in row 3
  EXPECT_FALSE(t.at(3).has_value());
  EXPECT_EQ(all_breakers_closed_time(plant, {1, 2}), 1.5);  // mask 3 = both
  EXPECT_FALSE(all_breakers_closed_time(plant, {1, 2, 3}).has_value());
}

TEST(FirstTimes, AllBreakersClosedNeedsThemClosedTogether) {
  // Breaker 1 closes at 0.5 s and opens at 1.0 s, when breaker 2 closes: never both at once.
  const Table plant = series({"breakers_closed_mask"}, {{0}, {1}, {2}, {2}});
  EXPECT_EQ(breaker_close_times(plant, {1, 2}).at(2), 1.0);
  EXPECT_FALSE(all_breakers_closed_time(plant, {1, 2}).has_value());
}

TEST(FirstTimes, MissingMaskOrNoBreakersGiveNull) {
  const Table plant = series({"ibr1_p_w"}, {{1}, {2}});
  EXPECT_FALSE(breaker_close_times(plant, {1}).at(1).has_value());
  EXPECT_FALSE(all_breakers_closed_time(plant, {1}).has_value());
  const Table masked = series({"breakers_closed_mask"}, {{1}});
  EXPECT_FALSE(all_breakers_closed_time(masked, {}).has_value());
}

TEST(FirstTimes, ANonMaskValueClosesNothing) {
  EXPECT_FALSE(mask_has_all(std::nan(""), {1}));
  EXPECT_FALSE(mask_has_all(1.5, {1}));
  EXPECT_FALSE(mask_has_all(-1, {1}));
  EXPECT_TRUE(mask_has_all(5, {1, 3}));
  EXPECT_FALSE(mask_has_all(5, {2}));
}

TEST(FirstTimes, SyncTimeIsTheFirstRowWithTheAgentFlagSet) {
  RunTables t;
  t.agents.emplace(1, series({"sync_local", "sync"}, {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}}));
  t.agents.emplace(2, series({"sync_local", "sync"}, {{0, 0}, {std::nan(""), 0}, {1, 0}}));
  t.agents.emplace(3, series({"other"}, {{1}}));
  const TimeById sync = first_agent_flag_times(t, {1, 2, 3, 4}, "sync");
  const TimeById local = first_agent_flag_times(t, {1, 2, 3, 4}, "sync_local");
  EXPECT_EQ(sync.at(1), 1.0);
  EXPECT_FALSE(sync.at(2).has_value());    // never set
  EXPECT_FALSE(sync.at(3).has_value());    // no such column
  EXPECT_FALSE(sync.at(4).has_value());    // no agent file
  EXPECT_EQ(local.at(1), 0.5);
  EXPECT_EQ(local.at(2), 1.0);             // NaN is not a set flag
}

}  // namespace
}  // namespace nmg::results
