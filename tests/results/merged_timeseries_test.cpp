#include <sstream>

#include <gtest/gtest.h>

#include "nmg/results/merged_timeseries.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

TEST(MergedTimeseries, JoinsAgentsAndRelaysOnTickWithEmptyFieldsForMissingRows) {
  RunTables t;
  t.plant = series({"ibr1_p_w", "breakers_closed_mask"}, {{1.5, 0}, {0.1, 1}, {-2, 1}}, 0.0111);
  // agent1 has no row at tick 1; agent2 has no file; relay1 has every row.
  t.agents.emplace(1, Table("agent1.csv", {"tick", "time_s", "sync_local", "sync"}, {{0, 0, 0, 0}, {2, 0.0222, 1, 1}}));
  t.relays.emplace(1, series({"close"}, {{0}, {1}, {1}}, 0.0111, "relay1.csv"));
  std::ostringstream out;
  write_merged_timeseries(out, t, testing::scenario(2, 1));
  EXPECT_EQ(out.str(),
            "tick,time_s,ibr1_p_w,breakers_closed_mask,agent1_sync_local,agent1_sync,relay1_close\n"
            "0,0.000000,1.5,0,0,0,0\n"
            "1,0.011100,0.10000000000000001,1,,,1\n"
            "2,0.022200,-2,1,1,1,1\n");
}

TEST(MergedTimeseries, AnAgentFileWithoutHeaderAddsNoColumns) {
  RunTables t;
  t.plant = series({"x"}, {{std::nan("")}});
  t.agents.emplace(1, Table("agent1.csv", {}, {}));
  std::ostringstream out;
  write_merged_timeseries(out, t, testing::scenario(1, 0));
  EXPECT_EQ(out.str(), "tick,time_s,x\n0,0.000000,nan\n");
}

}  // namespace
}  // namespace nmg::results
