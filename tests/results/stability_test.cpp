#include <cmath>

#include <gtest/gtest.h>

#include "nmg/results/metrics.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

constexpr double kTol = 1e-12;

MetricParams params_v400() {
  MetricParams p;
  p.v_star_v = 400.0;  // round numbers below
  return p;
}

// Two IBRs, two breakers, rows every 0.5 s from 0 to 2.5 s; both breakers
// closed from t = 1.0 s, so "after connection" (+1 s settle) is t >= 2.0 s.
RunTables connected_run() {
  RunTables t;
  t.plant = series({"ibr1_f_hz", "ibr1_v_peak_v", "ibr2_f_hz", "ibr2_v_peak_v", "breakers_closed_mask"},
                   {{60, 400, 60, 400, 0},
                    {60, 400, 60, 400, 1},
                    {60, 300, 60, 400, 3},
                    {60.02, 410, 59.95, 400, 3},
                    {60, 404, 60, 396, 3},
                    {60, 402, 60, 398, 3}});
  t.agents.emplace(1, series({"sync"}, {{0}, {1}}, 0.5, "agent1.csv"));
  return t;
}

TEST(Metrics, ComputesEachMetricOfAConnectedRun) {
  const Metrics m = compute_metrics(connected_run(), testing::scenario(2, 2), params_v400(), true);
  EXPECT_EQ(m.breaker_close_time_s.at(1), 0.5);
  EXPECT_EQ(m.breaker_close_time_s.at(2), 1.0);
  EXPECT_EQ(m.all_breakers_closed_time_s, 1.0);
  EXPECT_EQ(m.sync_time_s.at(1), 0.5);
  EXPECT_FALSE(m.sync_time_s.at(2).has_value());
  EXPECT_NEAR(*m.freq_dev_hz_final, 0.05, kTol);            // ibr2 at t = 1.5
  EXPECT_NEAR(*m.v_dev_pu_max_final, 10.0 / 400, kTol);     // ibr1 410 V at t = 1.5
  EXPECT_NEAR(*m.v_dev_pu_max_after_connection, 4.0 / 400, kTol);  // t >= 2.0: 404 and 396 V
  EXPECT_FALSE(m.p_share_error.has_value());                // no power recorded
  EXPECT_EQ(m.verdict.stable, true);
  EXPECT_TRUE(m.verdict.reasons.empty());
}

TEST(Metrics, NoVoltageAfterConnectionIfTheBreakersNeverAllClose) {
  RunTables t = connected_run();
  const Metrics m = compute_metrics(t, testing::scenario(2, 3), params_v400(), true);
  EXPECT_FALSE(m.all_breakers_closed_time_s.has_value());
  EXPECT_FALSE(m.v_dev_pu_max_after_connection.has_value());
  EXPECT_TRUE(m.v_dev_pu_max_final.has_value());
}

TEST(Stability, FalseWhenAMetricExceedsItsLimit) {
  MetricParams p = params_v400();
  p.stable_max_v_dev_pu = 0.02;  // 0.025 in the final window
  const Metrics m = compute_metrics(connected_run(), testing::scenario(2, 2), p, true);
  EXPECT_EQ(m.verdict.stable, false);
  ASSERT_EQ(m.verdict.reasons.size(), 1u);
  EXPECT_NE(m.verdict.reasons[0].find("v_dev_pu_max_final = 0.025 pu exceeds 0.02 pu"), std::string::npos)
      << m.verdict.reasons[0];
}

TEST(Stability, FalseWhenTheRunDidNotComplete) {
  const Metrics m = compute_metrics(connected_run(), testing::scenario(2, 2), params_v400(), false);
  EXPECT_EQ(m.verdict.stable, false);
}

TEST(Stability, FalseWhenAnyRecordedValueIsNotFinite) {
  RunTables t = connected_run();
  // A NaN before the final window, in an agent file: no metric sees it, the verdict does.
  t.agents[1] = series({"sync", "e_v"}, {{0, 0}, {1, std::nan("")}}, 0.5, "/run/agent1.csv");
  const Metrics m = compute_metrics(t, testing::scenario(2, 2), params_v400(), true);
  EXPECT_EQ(m.verdict.stable, false);
  ASSERT_EQ(m.verdict.reasons.size(), 1u);
  EXPECT_EQ(m.verdict.reasons[0], "not finite: agent1.csv: e_v = nan at t = 0.5 s");
}

TEST(Stability, NullWhenTheVoltageIsNotRecorded) {
  RunTables t;
  t.plant = series({"ibr1_omega_rad_s"}, {{376.99111843077515}, {376.99111843077515}});  // 2 pi 60
  const Metrics m = compute_metrics(t, testing::scenario(1, 0), MetricParams{}, true);
  EXPECT_NEAR(*m.freq_dev_hz_final, 0.0, 1e-12);
  EXPECT_FALSE(m.verdict.stable.has_value());
  ASSERT_EQ(m.verdict.reasons.size(), 1u);
  EXPECT_EQ(m.verdict.reasons[0], "v_dev_pu_max_final is not available");
}

TEST(Stability, FalseBeatsNull) {
  RunTables t;
  t.plant = series({"ibr1_f_hz"}, {{61}});  // 1 Hz off, and no voltage
  const Metrics m = compute_metrics(t, testing::scenario(1, 0), MetricParams{}, true);
  EXPECT_EQ(m.verdict.stable, false);
  EXPECT_EQ(m.verdict.reasons.size(), 2u);
}

}  // namespace
}  // namespace nmg::results
