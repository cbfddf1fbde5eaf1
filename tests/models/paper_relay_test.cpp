// The paper relay behind the relay core: closes only on fresh IBR_SYNC = 1 from every side
// (relay_logic.h), however old the data is counted in ticks, and stays closed (Fig. 4 latch).
#include <gtest/gtest.h>

#include "nmg/models/paper_relay.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::models {
namespace {

sim::NeighbourView<sim::SyncData> side(std::uint16_t ibr, bool sync, Tick sent, bool live = true) {
  return {ibr, live, HeldSample<sim::SyncData>{sent, sim::SyncData{ibr, sync, sync}}};
}

sim::RelayTickInput at_tick(Tick k, std::vector<sim::NeighbourView<sim::SyncData>> sides) {
  sim::RelayTickInput in;
  in.clock.tick = k;
  in.clock.last_tick = 1000;
  in.sides = std::move(sides);
  return in;
}

class PaperRelayTest : public ::testing::Test {
 protected:
  Scenario s = load_scenario(std::string(NMG_SOURCE_DIR) + "/configs/ieee123_nmg7.yaml");
  // relays.paper.sync_max_age_ms: 500 at 11.1 ms: 45 ticks (499.5 ms) is fresh, 46 is not.
  PaperRelay relay{s, 1};
};

TEST_F(PaperRelayTest, ClosesOnFreshSyncFromBothSidesAndLatches) {
  EXPECT_FALSE(relay.step(at_tick(100, {side(1, true, 100), side(2, false, 100)})));
  EXPECT_TRUE(relay.step(at_tick(101, {side(1, true, 101), side(2, true, 101)})));
  EXPECT_TRUE(relay.step(at_tick(102, {side(1, false, 102), side(2, false, 102)})));  // latched
}

TEST_F(PaperRelayTest, NeverClosesOnStaleMissingOrLostData) {
  EXPECT_FALSE(relay.step(at_tick(200, {side(1, true, 200), side(2, true, 200 - 46)})));  // 510.6 ms old
  EXPECT_FALSE(relay.step(at_tick(201, {side(1, true, 201), {2, true, std::nullopt}})));  // nothing yet
  EXPECT_FALSE(relay.step(at_tick(202, {side(1, true, 202), side(2, true, 202, false)})));  // lost
  EXPECT_TRUE(relay.step(at_tick(203, {side(1, true, 203), side(2, true, 203 - 45)})));  // 499.5 ms: fresh
}

}  // namespace
}  // namespace nmg::models
