#include <cmath>

#include <gtest/gtest.h>

#include "nmg/results/metrics_json.h"

namespace nmg::results {
namespace {

TEST(MetricsJson, WritesEveryMetricWithNullForMissingOrNonFinite) {
  Metrics m;
  m.sync_time_s = {{1, 2.5}, {2, std::nullopt}};
  m.breaker_close_time_s = {{3, 1.25}};
  m.freq_dev_hz_final = 0.01;
  m.p_share_error = std::nan("");
  m.verdict = {false, {"because"}};
  MetricParams p;
  p.final_window_s = 2.0;
  const nlohmann::json j = metrics_to_json(m, p);
  EXPECT_EQ(j["sync_time_s"]["1"], 2.5);
  EXPECT_TRUE(j["sync_time_s"]["2"].is_null());
  EXPECT_TRUE(j["sync_local_time_s"].is_object());
  EXPECT_EQ(j["breaker_close_time_s"]["3"], 1.25);
  EXPECT_TRUE(j["all_breakers_closed_time_s"].is_null());
  EXPECT_EQ(j["freq_dev_hz_final"], 0.01);
  EXPECT_TRUE(j["p_share_error"].is_null());
  EXPECT_TRUE(j.contains("q_share_error"));
  EXPECT_TRUE(j.contains("v_dev_pu_max_after_connection"));
  EXPECT_TRUE(j.contains("v_dev_pu_max_final"));
  EXPECT_EQ(j["stable"], false);
  EXPECT_EQ(j["stable_reasons"][0], "because");
  EXPECT_EQ(j["metric_parameters"]["final_window_s"], 2.0);
  EXPECT_EQ(j["metric_parameters"]["f_star_hz"], 60.0);
  EXPECT_NEAR(j["metric_parameters"]["v_star_v"].get<double>(), 391.918358845308, 1e-9);
  EXPECT_EQ(j["metric_parameters"]["settle_after_connection_s"], 1.0);
  EXPECT_EQ(j["metric_parameters"]["stable_max_freq_dev_hz"], 0.1);
  EXPECT_EQ(j["metric_parameters"]["stable_max_v_dev_pu"], 0.1);
}

TEST(MetricsJson, NullStableWhenItCannotBeJudged) {
  Metrics m;
  m.verdict = {std::nullopt, {"v_dev_pu_max_final is not available"}};
  EXPECT_TRUE(metrics_to_json(m, MetricParams{})["stable"].is_null());
}

TEST(MetricsJson, ReplacingResultsKeepsRunFactsAndDropsStaleFields) {
  nlohmann::json summary = {{"completed", true}, {"seed", 3}, {"plot_error", "old"}, {"freq_dev_hz_final", 9.0}};
  replace_results_fields(summary, {{"freq_dev_hz_final", 0.5}, {"stable", true}});
  EXPECT_EQ(summary["completed"], true);
  EXPECT_EQ(summary["seed"], 3);
  EXPECT_FALSE(summary.contains("plot_error"));
  EXPECT_EQ(summary["freq_dev_hz_final"], 0.5);
  EXPECT_EQ(summary["stable"], true);
}

}  // namespace
}  // namespace nmg::results
