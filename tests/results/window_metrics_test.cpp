#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "nmg/results/deviation_metrics.h"
#include "nmg/results/metrics.h"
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

TEST(ShareMetrics, SkipsIbrsWithoutSetpoint) {
  RunTables t;
  t.plant = series({"ibr1_p_w", "ibr2_p_w", "ibr3_p_w"}, {{55, 45, 5}});
  t.agents.emplace(1, series({"p_star_w"}, {{50}}));
  t.agents.emplace(2, series({"p_star_w"}, {{50}}));
  t.agents.emplace(3, series({"p_star_w"}, {{0}}));  // P3* = 0: P3 / P3* would be inf
  const auto e = share_error(t, {1, 2, 3}, Quantity::ActivePower, "p_star_w", 1.0, {0, 1});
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

// Ratings 1 MVA, 0.5 MVA and 0.25 MVA: the per-unit figures below are exact in binary.
std::vector<IbrConfig> rated_ibrs() {
  std::vector<IbrConfig> ibrs = testing::scenario(3, 0).ibrs;
  ibrs[0].rating_va = 1e6;
  ibrs[1].rating_va = 0.5e6;
  ibrs[2].rating_va = 0.25e6;
  return ibrs;
}

TEST(RatedShare, EqualReactivePowerPerRatingGivesZero) {
  const Table plant = series({"ibr1_q_var", "ibr2_q_var", "ibr3_q_var"}, {{200e3, 100e3, 50e3}, {-80e3, -40e3, -20e3}});
  EXPECT_EQ(*rated_share_error(plant, rated_ibrs(), Quantity::ReactivePower, {0, 2}), 0.0);
}

TEST(RatedShare, IsTheMeanSpreadInPerUnitOfRatingOverTheFinalWindow) {
  // Final 1 s = rows 3, 4, 5. Per unit (Q / S): row 3 (0.2, 0.2, 0.2): 0; row 4 (0.25, 0.1, 0.2): 0.15;
  // row 5 (0.1, 0.2, 0.4): 0.3. Mean 0.15. Row 0's wild spread is before the window.
  const Table plant = series({"ibr1_q_var", "ibr2_q_var", "ibr3_q_var"}, {{900e3, 0, 0},
                                                                          {0, 0, 0},
                                                                          {0, 0, 0},
                                                                          {200e3, 100e3, 50e3},
                                                                          {250e3, 50e3, 50e3},
                                                                          {100e3, 100e3, 100e3}});
  const auto e = rated_share_error(plant, rated_ibrs(), Quantity::ReactivePower, final_rows(plant, 1.0));
  EXPECT_NEAR(*e, 0.15, kTol);
  EXPECT_NEAR(per_unit_spread({0.25, 0.1, 0.2}), 0.15, kTol);
}

TEST(RatedShare, NullWithoutTheColumnOrRowsAndNanWithANan) {
  const Table plant = series({"ibr1_q_var", "ibr2_q_var"}, {{1, std::nan("")}});
  EXPECT_FALSE(rated_share_error(plant, rated_ibrs(), Quantity::ReactivePower, {0, 1}).has_value());  // no ibr3
  EXPECT_FALSE(circulating_power(plant, {1, 2}, Quantity::ReactivePower, {1, 1}).has_value());
  EXPECT_TRUE(std::isnan(*circulating_power(plant, {1, 2}, Quantity::ReactivePower, {0, 1})));
  EXPECT_TRUE(std::isnan(per_unit_spread({0.1, std::nan("")})));
}

TEST(CirculatingPower, OneIbrExportingWhatTheOtherAbsorbsCirculatesAllOfIt) {
  const Table plant = series({"ibr1_q_var", "ibr2_q_var"}, {{100e3, -100e3}});
  EXPECT_NEAR(*circulating_power(plant, {1, 2}, Quantity::ReactivePower, {0, 1}), 100e3, kTol);
}

TEST(CirculatingPower, IsWhatTheAbsorbersTakeMeanOverTheWindow) {
  // (300, -100, -50): 150 delivered to the loads, 150 pushed into IBRs 2 and 3. All of one sign: 0.
  EXPECT_EQ(circulating({300, -100, -50}), 150.0);
  EXPECT_EQ(circulating({300, 100, 50}), 0.0);
  EXPECT_EQ(circulating({-300, -100}), 0.0);
  const Table plant = series({"ibr1_p_w", "ibr2_p_w"}, {{300, -100}, {200, 200}});  // 100, then 0
  EXPECT_EQ(*circulating_power(plant, {1, 2}, Quantity::ActivePower, {0, 2}), 50.0);
}

// The old Q share error divided by the setpoint (and by a mean near zero): an
// IBR told to absorb reactive power made it meaningless. Now nothing divides by Q*.
TEST(RatedShare, ANegativeReactiveSetpointLeavesEveryMetricDefined) {
  const Scenario s = testing::scenario(2, 0);  // ratings 1 MVA
  RunTables t;
  t.plant = series({"ibr1_p_w", "ibr1_q_var", "ibr2_p_w", "ibr2_q_var"}, {{100e3, 60e3, 100e3, -40e3}});
  t.agents.emplace(1, series({"p_star_w", "q_star_var"}, {{100e3, 50e3}}, 0.5, "agent1.csv"));
  t.agents.emplace(2, series({"p_star_w", "q_star_var"}, {{100e3, -50e3}}, 0.5, "agent2.csv"));
  const Metrics m = compute_metrics(t, s, MetricParams{}, true);
  ASSERT_TRUE(m.q_share_error && m.q_circulating_var && m.p_share_error && m.p_share_error_rated);
  EXPECT_NEAR(*m.q_share_error, 0.1, kTol);      // 0.06 - (-0.04) pu
  EXPECT_NEAR(*m.q_circulating_var, 40e3, kTol);  // (100k - 20k) / 2
  EXPECT_EQ(*m.p_share_error, 0.0);
  EXPECT_EQ(*m.p_share_error_rated, 0.0);
  EXPECT_EQ(*m.p_circulating_w, 0.0);
}

}  // namespace
}  // namespace nmg::results
