// Breaker handling: closing 13-18 (breaker 1) between MG1 and MG2 with the two inverters at
// different fixed angles makes power flow from one microgrid into the other, as the phasor
// power flow of the joined network says; opening it restores each island's own load.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

constexpr double kSettle_s = 0.6;  // as in islanded_microgrid_test.cpp: P filter at e^-19
// Joined, the two fixed-angle inverters show a slow mode (P1 swings by 0.3 % at about 1.5 Hz,
// measured every 0.2 s: 526.4, 527.0, 525.5, 525.0, 524.95, 524.97, 524.98 kW) that is settled
// to 1e-5 about 1.2 s after closing.
constexpr double kSettleJoined_s = 1.5;
constexpr int kAverageCycles = 6;
// IBR1 leads IBR2 by 2 degrees: with about 0.2 pu between the two capacitors (two 5 %
// transformers, two 4 % L_g, the MGs' lines), some 150 kW cross the breaker, well above the
// 0.5 % band of the phasor comparison.
constexpr double kDelta1_rad = 2.0 * std::numbers::pi / 180.0;
constexpr double kPowerTolerance = 5e-3;  // as in islanded_microgrid_test.cpp
constexpr std::uint16_t kBreaker13_18 = 1;

double relative(double got, double want) { return (got - want) / std::abs(want); }

TEST(Breakers, ClosingJoinsTwoMicrogridsAndOpeningRestoresThem) {
  EmtPlantModel plant(test_config());
  apply_fixed_references(plant, {{1, kDelta1_rad}});
  run_for(plant, kSettle_s);
  const auto islanded = average_over_cycles(plant, kAverageCycles);

  plant.set_breaker(kBreaker13_18, true);
  EXPECT_TRUE(plant.breaker_closed(kBreaker13_18));
  run_for(plant, kSettleJoined_s);
  const auto joined = average_over_cycles(plant, kAverageCycles);
  const PhasorAnswer want = phasor_answer(plant, joined, {"13-18"});
  const double moved_w = joined.at(1).p_w - islanded.at(1).p_w;
  std::cout << "[ measured ] closed: P1 " << joined.at(1).p_w / 1e3 << " kW (phasor " << want.p_w.at(1) / 1e3
            << "), P2 " << joined.at(2).p_w / 1e3 << " kW (phasor " << want.p_w.at(2) / 1e3 << "); P1 rose by "
            << moved_w / 1e3 << " kW\n";
  EXPECT_NEAR(relative(joined.at(1).p_w, want.p_w.at(1)), 0.0, kPowerTolerance);
  EXPECT_NEAR(relative(joined.at(2).p_w, want.p_w.at(2)), 0.0, kPowerTolerance);
  // Power crosses the breaker: P1 rises, P2 falls by about as much (the loads barely change).
  EXPECT_GT(moved_w, 0.1 * islanded.at(1).p_w);
  EXPECT_NEAR(islanded.at(2).p_w - joined.at(2).p_w, moved_w, 0.2 * moved_w);
  // The other microgrids do not see it.
  EXPECT_NEAR(joined.at(3).p_w, islanded.at(3).p_w, 1e-3 * islanded.at(3).p_w);

  plant.set_breaker(kBreaker13_18, false);
  EXPECT_FALSE(plant.breaker_closed(kBreaker13_18));
  run_for(plant, kSettle_s);
  const auto reopened = average_over_cycles(plant, kAverageCycles);
  for (std::uint16_t id : {1, 2}) {
    std::cout << "[ measured ] reopened: P" << id << " " << reopened.at(id).p_w / 1e3 << " kW (islanded "
              << islanded.at(id).p_w / 1e3 << ")\n";
    EXPECT_NEAR(relative(reopened.at(id).p_w, islanded.at(id).p_w), 0.0, 1e-3);
  }
  EXPECT_EQ(plant.simulation().stats().refactorizations, 2);  // one per breaker event
}

}  // namespace
}  // namespace nmg::emt_plant::test
