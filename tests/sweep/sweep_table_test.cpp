// sweep.csv: a row per run, the metrics of summary.json as columns.
#include <gtest/gtest.h>

#include <sstream>

#include "nmg/sweep/sweep_table.h"

namespace nmg::sweep {
namespace {

SweepPlan two_runs() {
  SweepPlan plan;
  plan.name = "t";
  plan.fields = {"communication.t_com_ms"};
  plan.runs = {{"p000-s1", 0, 1, {{"communication.t_com_ms", "500"}}},
               {"p001-s1", 1, 1, {{"communication.t_com_ms", "1000"}}}};
  return plan;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(MetricValues, FlattensNumbersAndFlagsAndLeavesOutRunFacts) {
  const nlohmann::json summary = nlohmann::json::parse(R"({
    "scenario": "x.yaml", "seed": 3, "completed": true, "wall_time_s": 9.5, "domain_id": 4,
    "sim_time_s": 6.0, "stable": null, "all_breakers_closed_time_s": 2.5,
    "sync_time_s": {"1": 1.25, "2": null},
    "closings": [{"breaker_id": 1}], "closings_total": 6,
    "closings_worst": {"max_abs_angle_deg": 3.5, "max_inrush_ratio": null},
    "stable_reasons": ["no voltage"], "plot_error": "none", "metric_parameters": {"final_window_s": 1.0},
    "p_share_ok": true})");
  const MetricValues m = metric_values(summary);
  EXPECT_EQ(m.at("all_breakers_closed_time_s"), "2.5");
  EXPECT_EQ(m.at("sync_time_s.1"), "1.25");
  EXPECT_EQ(m.at("sync_time_s.2"), "");
  EXPECT_EQ(m.at("closings_worst.max_abs_angle_deg"), "3.5");
  EXPECT_EQ(m.at("closings_worst.max_inrush_ratio"), "");
  EXPECT_EQ(m.at("closings_total"), "6");
  EXPECT_EQ(m.at("stable"), "");
  EXPECT_EQ(m.at("p_share_ok"), "true");
  EXPECT_EQ(m.at("sim_time_s"), "6.0");
  for (const char* gone : {"scenario", "seed", "completed", "wall_time_s", "domain_id", "closings", "stable_reasons",
                           "plot_error", "metric_parameters.final_window_s"})
    EXPECT_EQ(m.count(gone), 0u) << gone;
}

TEST(SweepCsv, OneRowPerRunWithStatusReasonAndMetrics) {
  const SweepPlan plan = two_runs();
  std::vector<RunResult> results(2);
  results[0].verdict = RunVerdict{RunStatus::Ok, ""};
  results[0].wall_time_s = 3.25;
  results[0].summary = nlohmann::json{{"closings_worst", {{"max_abs_angle_deg", 2.0}}}, {"sync_time_s", {{"1", 1.5}}}};
  results[1].verdict = RunVerdict{RunStatus::Failed, "bad input: f.yaml: a, b: must be \"x\""};
  results[1].wall_time_s = 0.1;
  const auto rows = lines(sweep_csv(plan, results));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "id,communication.t_com_ms,seed,status,reason,wall_time_s,closings_worst.max_abs_angle_deg,"
                     "sync_time_s.1");
  EXPECT_EQ(rows[1], "p000-s1,500,1,ok,,3.250,2.0,1.5");
  EXPECT_EQ(rows[2], "p001-s1,1000,1,failed,\"bad input: f.yaml: a, b: must be \"\"x\"\"\",0.100,,");
}

TEST(SweepCsv, ARunWithoutAResultIsPending) {
  const SweepPlan plan = two_runs();
  const auto rows = lines(sweep_csv(plan, std::vector<RunResult>(2)));
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], "id,communication.t_com_ms,seed,status,reason,wall_time_s");
  EXPECT_EQ(rows[1], "p000-s1,500,1,pending,,");
}

}  // namespace
}  // namespace nmg::sweep
