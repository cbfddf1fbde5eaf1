// The paper relay behind the relay core: closes only on fresh IBR_SYNC = 1 from every side
// (relay_logic.h), however old the data is counted in ticks, and stays closed (Fig. 4 latch).
#include <gtest/gtest.h>

#include "nmg/models/paper_relay.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::models {
namespace {

sim::NeighbourView<nmg::SyncData> side(std::uint16_t ibr, bool sync, Tick sent, bool live = true) {
  return {ibr, live, HeldSample<nmg::SyncData>{sent, nmg::SyncData{ibr, sync, sync, 0.0, 0.0}}};
}

sim::RelayTickInput at_tick(Tick k, std::vector<sim::NeighbourView<nmg::SyncData>> sides) {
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

// Fig. 4's reset end to end: the plant says it opened the breaker (a trip);
// the relay opens its latch at once, and closes again only after it has seen
// the sides' sync low and then high again, never on the sync it had before.
TEST_F(PaperRelayTest, APlantOpeningResetsTheLatchAndOnlyAFreshRisingSyncClosesAgain) {
  EXPECT_TRUE(relay.step(at_tick(300, {side(1, true, 300), side(2, true, 300)})));
  sim::RelayTickInput opened = at_tick(301, {side(1, true, 301), side(2, true, 301)});
  opened.breaker_id = 1;
  opened.clock.breakers_reset = id_bit(1);
  EXPECT_FALSE(relay.step(opened));  // reset dominates, though both sides still say synced
  EXPECT_FALSE(relay.step(at_tick(302, {side(1, true, 302), side(2, true, 302)})));  // the old sync
  EXPECT_FALSE(relay.step(at_tick(303, {side(1, false, 303), side(2, true, 303)})));  // it falls: re-armed
  EXPECT_TRUE(relay.step(at_tick(304, {side(1, true, 304), side(2, true, 304)})));   // and rises anew
}

TEST_F(PaperRelayTest, AnotherBreakersResetLeavesThisLatchAlone) {
  EXPECT_TRUE(relay.step(at_tick(400, {side(1, true, 400), side(2, true, 400)})));
  sim::RelayTickInput other = at_tick(401, {side(1, true, 401), side(2, true, 401)});
  other.breaker_id = 1;
  other.clock.breakers_reset = id_bit(2);
  EXPECT_TRUE(relay.step(other));
}

}  // namespace
}  // namespace nmg::models
