#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "nmg/results/deviation_metrics.h"
#include "nmg/results/share_metrics.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

// Sums of a few doubles: exact to a few ulps.
constexpr double kTol = 1e-12;

// Rows at t = 0 .. 2.5 s every 0.5 s; the final 1 s is rows 3, 4, 5 (t >= 1.5).
TEST(WindowMetrics, FinalRowsAreTheLastSecondIncludingItsFirstTick) {
  const Table t = series({"x"}, {{0}, {0}, {0}, {0}, {0}, {0}});
  const RowRange w = final_rows(t, 1.0);
  EXPECT_EQ(w.begin, 3u);
  EXPECT_EQ(w.end, 6u);
  EXPECT_EQ(rows_from(t, 2.0).begin, 4u);
  EXPECT_TRUE(rows_from(t, 9.0).empty());
}

TEST(WindowMetrics, FrequencyDeviationIsTheLargestOverIbrsInTheFinalWindow) {
  const Table plant = series({"ibr1_f_hz", "ibr2_f_hz"},
                             {{60, 60}, {60.5, 60}, {59.0, 60}, {60.02, 59.95}, {59.97, 60.03}, {60.01, 60}});
  // Row 2's 1 Hz is before the window; in it: |dev| 0.02, 0.03, 0.01 and 0.05, 0.03, 0.
  const auto dev = max_deviation(plant, {1, 2}, Quantity::Frequency, 60.0, 1.0, final_rows(plant, 1.0));
  ASSERT_TRUE(dev.has_value());
  EXPECT_NEAR(*dev, 0.05, kTol);
}

TEST(WindowMetrics, StandinFrequencyComesFromOmega) {
  const double two_pi = 2 * std::numbers::pi;
  const Table plant = series({"ibr1_omega_rad_s"}, {{two_pi * 60.2}, {two_pi * 59.9}});
  const auto dev = max_deviation(plant, {1}, Quantity::Frequency, 60.0, 1.0, {0, 2});
  EXPECT_NEAR(*dev, 0.2, kTol);
}

TEST(WindowMetrics, VoltageDeviationIsPerUnitOfVStar) {
  const Table plant = series({"ibr1_v_peak_v", "ibr2_v_peak_v"}, {{300, 400}, {420, 396}, {404, 390}});
  // Rows 1, 2: |V - 400| / 400 = 0.05, 0.01, 0.01, 0.025.
  EXPECT_NEAR(*max_deviation(plant, {1, 2}, Quantity::Voltage, 400, 400, {1, 3}), 0.05, kTol);
  EXPECT_NEAR(*max_deviation(plant, {1, 2}, Quantity::Voltage, 400, 400, {0, 3}), 0.25, kTol);
}

TEST(WindowMetrics, DeviationIsNullWithoutTheColumnOrRowsAndNanWithANan) {
  const Table plant = series({"ibr1_f_hz"}, {{60}, {std::nan("")}, {61}});
  EXPECT_FALSE(max_deviation(plant, {1, 2}, Quantity::Frequency, 60, 1, {0, 3}).has_value());  // no ibr2
  EXPECT_FALSE(max_deviation(plant, {1}, Quantity::Frequency, 60, 1, {3, 3}).has_value());
  EXPECT_TRUE(std::isnan(*max_deviation(plant, {1}, Quantity::Frequency, 60, 1, {0, 3})));
  EXPECT_FALSE(max_deviation(plant, {1}, Quantity::Voltage, 400, 400, {0, 3}).has_value());
}

TEST(ShareMetrics, SpreadIsRangeOverMeanRatio) {
  EXPECT_NEAR(ratio_spread({1.2, 0.9, 0.9}), 0.3, kTol);  // (1.2 - 0.9) / 1.0
  EXPECT_NEAR(ratio_spread({2.0, 1.0}), 2.0 / 3.0, kTol);  // 1 / 1.5
  EXPECT_EQ(ratio_spread({0.7}), 0.0);
  EXPECT_TRUE(std::isnan(ratio_spread({1.0, std::nan("")})));
}

RunTables p_share_run() {
  RunTables t;
  t.plant = series({"ibr1_p_w", "ibr2_p_w"}, {{0, 0}, {50, 50}, {90, 190}, {100, 200}, {110, 180}, {120, 240}});
  t.agents.emplace(1, series({"p_star_w"}, {{100}, {100}, {100}, {100}, {100}, {100}}, 0.5, "agent1.csv"));
  t.agents.emplace(2, series({"p_star_w"}, {{200}, {200}, {200}, {200}, {200}, {200}}, 0.5, "agent2.csv"));
  return t;
}

TEST(ShareMetrics, PShareErrorIsTheWorstTickOfTheFinalWindow) {
  const RunTables t = p_share_run();
  // Ticks 3, 4, 5: ratios (1.0, 1.0), (1.1, 0.9), (1.2, 1.2): spreads 0, 0.2, 0.
  const auto e = share_error(t, {1, 2}, Quantity::ActivePower, "p_star_w", 1.0, final_rows(t.plant, 1.0));
  EXPECT_NEAR(*e, 0.2, kTol);
}

TEST(ShareMetrics, UsesTheSetpointOfTheSameTick) {
  RunTables t = p_share_run();
  // After connection P2* doubles at tick 4: ratios (1.1, 180/400 = 0.45): spread 0.65 / 0.775.
  t.agents[2] = series({"p_star_w"}, {{200}, {200}, {200}, {200}, {400}, {480}}, 0.5, "agent2.csv");
  const auto e = share_error(t, {1, 2}, Quantity::ActivePower, "p_star_w", 1.0, final_rows(t.plant, 1.0));
  EXPECT_NEAR(*e, 0.65 / 0.775, kTol);
}

TEST(ShareMetrics, AnAgentWithoutARowAtATickIsLeftOutOfThatTick) {
  RunTables t = p_share_run();
  // agent2 recorded ticks 0..3 only (killed): ticks 4 and 5 hold IBR 1 alone.
  t.agents[2] = series({"p_star_w"}, {{200}, {200}, {200}, {210}}, 0.5, "agent2.csv");
  const auto e = share_error(t, {1, 2}, Quantity::ActivePower, "p_star_w", 1.0, final_rows(t.plant, 1.0));
  EXPECT_NEAR(*e, (1.0 - 200.0 / 210) / ((1.0 + 200.0 / 210) / 2), kTol);  // tick 3 only
}

TEST(ShareMetrics, QShareSkipsIbrsWithoutReactiveSetpoint) {
  RunTables t;
  t.plant = series({"ibr1_q_var", "ibr2_q_var", "ibr3_q_var"}, {{55, 45, 5}});
  t.agents.emplace(1, series({"q_star_var"}, {{50}}));
  t.agents.emplace(2, series({"q_star_var"}, {{50}}));
  t.agents.emplace(3, series({"q_star_var"}, {{0}}));  // Q3* = 0: Q3 / Q3* would be inf
  const auto e = share_error(t, {1, 2, 3}, Quantity::ReactivePower, "q_star_var", 1.0, {0, 1});
  EXPECT_NEAR(*e, 0.2, kTol);  // ratios 1.1 and 0.9
}

TEST(ShareMetrics, NullWithoutSetpointsOrMeasurements) {
  RunTables t;
  t.plant = series({"ibr1_p_w"}, {{1}});
  t.agents.emplace(1, series({"omega_cmd_rad_s"}, {{377}}));  // stand-in agent: no p_star_w
  EXPECT_FALSE(share_error(t, {1}, Quantity::ActivePower, "p_star_w", 1.0, {0, 1}).has_value());
  EXPECT_FALSE(share_error(t, {1}, Quantity::ReactivePower, "q_star_var", 1.0, {0, 1}).has_value());
  t.agents[1] = series({"p_star_w"}, {{0}});
  EXPECT_FALSE(share_error(t, {1}, Quantity::ActivePower, "p_star_w", 1.0, {0, 1}).has_value());  // all skipped
}

TEST(ShareMetrics, NanPowerMakesTheErrorNan) {
  RunTables t = p_share_run();
  t.plant = series({"ibr1_p_w", "ibr2_p_w"}, {{0, 0}, {0, 0}, {0, 0}, {100, 200}, {std::nan(""), 200}, {100, 200}});
  EXPECT_TRUE(std::isnan(
      *share_error(t, {1, 2}, Quantity::ActivePower, "p_star_w", 1.0, final_rows(t.plant, 1.0))));
}

}  // namespace
}  // namespace nmg::results
