// The plots' data: mean and spread over seeds per value of a field, one
// line per combination of the other fields' values; only ok runs count.
#include <gtest/gtest.h>

#include "nmg/sweep/sweep_plots.h"

namespace nmg::sweep {
namespace {

RunResult ok_with(double y) {
  RunResult r;
  r.verdict = RunVerdict{RunStatus::Ok, ""};
  r.summary = nlohmann::json{{"m", y}, {"flag", y > 2}};
  return r;
}

TEST(SweepPlots, MeanAndSpreadOverSeedsPerLineOfTheOtherField) {
  SweepSpec spec;
  spec.name = "p";
  spec.seeds = {1, 2};
  spec.fields = {{"a", {"10", "20"}}, {"b", {"x", "y"}}};
  const SweepPlan plan = expand_runs(spec);  // (10,x) (10,y) (20,x) (20,y), two seeds each
  std::vector<RunResult> results;
  for (double y : {1.0, 3.0, 5.0, 5.0, 2.0, 4.0, 7.0, 9.0}) results.push_back(ok_with(y));
  results[7].verdict = RunVerdict{RunStatus::Failed, "no"};  // (20,y) seed 2: left out
  const auto plots = sweep_plots(plan, results);
  ASSERT_EQ(plots.size(), 4u);  // {flag, m} x {a, b}
  const SweepPlot* m_vs_a = nullptr;
  for (const auto& p : plots)
    if (p.metric == "m" && p.field == "a") m_vs_a = &p;
  ASSERT_NE(m_vs_a, nullptr);
  EXPECT_EQ(m_vs_a->png_file, "m__vs__a.png");
  EXPECT_TRUE(m_vs_a->x_labels.empty());  // numbers: plotted at their values
  ASSERT_EQ(m_vs_a->series.size(), 2u);
  EXPECT_EQ(m_vs_a->series[0].label, "b = x");
  ASSERT_EQ(m_vs_a->series[0].points.size(), 2u);
  EXPECT_EQ(m_vs_a->series[0].points[0].x, 10);
  EXPECT_DOUBLE_EQ(m_vs_a->series[0].points[0].mean(), 2.0);  // seeds 1 and 3
  EXPECT_DOUBLE_EQ(m_vs_a->series[0].points[0].min(), 1.0);
  EXPECT_DOUBLE_EQ(m_vs_a->series[0].points[0].max(), 3.0);
  EXPECT_DOUBLE_EQ(m_vs_a->series[0].points[1].mean(), 3.0);  // 2 and 4
  EXPECT_EQ(m_vs_a->series[1].points[1].ys, std::vector<double>{7.0});  // the failed seed is not there
  for (const auto& p : plots) {
    if (p.metric == "m" && p.field == "b") {
      EXPECT_EQ(p.x_labels, (std::vector<std::string>{"x", "y"}));  // words: at 0, 1 with their names
      EXPECT_EQ(p.series[0].label, "a = 10");
    }
    if (p.metric == "flag" && p.field == "a") {
      EXPECT_DOUBLE_EQ(p.series[0].points[0].mean(), 0.5);  // 1 > 2 is false, 3 > 2 true
    }
  }
  const std::string script = plots_script(plots, "p");
  for (const auto& p : plots) EXPECT_NE(script.find("set output '" + p.png_file + "'"), std::string::npos);
  EXPECT_NE(script.find("yerrorlines"), std::string::npos);
}

TEST(SweepPlots, NoneWithoutVariedFieldsOrValues) {
  SweepSpec spec;
  spec.name = "p";
  spec.seeds = {1, 2};
  const SweepPlan plan = expand_runs(spec);
  EXPECT_TRUE(sweep_plots(plan, {ok_with(1), ok_with(2)}).empty());
  spec.fields = {{"a", {"1"}}};
  EXPECT_TRUE(sweep_plots(expand_runs(spec), std::vector<RunResult>(2)).empty());
}

TEST(SweepPlots, FileNamesKeepOnlySafeCharacters) {
  EXPECT_EQ(file_name_part("ibrs[2].p_star_kw"), "ibrs_2_.p_star_kw");
  EXPECT_EQ(file_name_part("a/b c"), "a_b_c");
}

}  // namespace
}  // namespace nmg::sweep
