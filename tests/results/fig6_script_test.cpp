#include <gtest/gtest.h>

#include "nmg/results/fig6_script.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// An EMT-like IBR 1 (every quantity) and a stand-in-like IBR 2 (P, omega, theta).
Table mixed_plant() {
  return series({"ibr1_p_w", "ibr1_q_var", "ibr1_v_peak_v", "ibr1_f_hz", "ibr1_theta_rad", "ibr2_p_w",
                 "ibr2_omega_rad_s", "ibr2_theta_rad"},
                {{1, 2, 3, 4, 5, 6, 7, 8}, {1, 2, 3, 4, 5, 6, 7, 8}}, 2.0);
}

TEST(Fig6Script, DrawsEachRecordedQuantityInItsPanelUnit) {
  Scenario s = testing::scenario(2, 0, "it's a test");
  const std::string gp = fig6_script(fig6_plot(mixed_plant(), s, {}, 400.0));
  EXPECT_TRUE(has(gp, "set terminal pngcairo size 1600,2000"));
  EXPECT_TRUE(has(gp, "set output 'fig6.png'"));
  EXPECT_TRUE(has(gp, "set multiplot layout 5,1 title 'it''s a test'"));  // gnuplot's quote escape
  EXPECT_TRUE(has(gp, "set xrange [0:2]"));
  EXPECT_TRUE(has(gp, "'fig6.csv' using (column('time_s')):(column('ibr1_p_w')*0.001)"));  // kW
  EXPECT_TRUE(has(gp, "title 'IBR2'"));
  EXPECT_TRUE(has(gp, "(column('ibr1_f_hz')*1)"));
  EXPECT_TRUE(has(gp, "(column('ibr2_omega_rad_s')*0.15915494309189535)"));  // 1 / (2 pi)
  EXPECT_TRUE(has(gp, "(column('ibr1_q_var')*0.001)"));                       // kvar
  EXPECT_FALSE(has(gp, "ibr2_q_var"));
  EXPECT_TRUE(has(gp, "(column('ibr2_theta_rad')*57.295779513082323)"));  // deg
  EXPECT_TRUE(has(gp, "380 with lines dashtype 2"));                      // V* - 5 %
  EXPECT_TRUE(has(gp, "420 with lines dashtype 2"));                      // V* + 5 %
  EXPECT_FALSE(has(gp, "not recorded"));
}

TEST(Fig6Script, MarksAQuantityNoIbrRecords) {
  const Table plant = series({"ibr1_p_w", "ibr1_theta_rad"}, {{1, 2}, {3, 4}});
  const std::string gp = fig6_script(fig6_plot(plant, testing::scenario(1, 0), {}, 400.0));
  EXPECT_TRUE(has(gp, "'f is not recorded by the plant'"));
  EXPECT_TRUE(has(gp, "'Q is not recorded by the plant'"));
  EXPECT_TRUE(has(gp, "'V is not recorded by the plant'"));
  EXPECT_FALSE(has(gp, "with lines dashtype 2 linecolor rgb 'black'"));  // no V band without V
}

TEST(Fig6Script, MarksBreakerClosingsAndGroupsSimultaneousOnes) {
  Scenario s = testing::scenario(1, 3);
  s.breakers[0].name = "13-18";
  const TimeById closes = {{1, 2.0}, {2, 2.01}, {3, std::nullopt}};  // 2.01 - 2.0 < 1 % of the 10 s axis
  const Table plant = series({"ibr1_p_w"}, {{1}, {2}}, 10.0);
  const Fig6Plot p = fig6_plot(plant, s, closes, 400.0);
  ASSERT_EQ(p.closings.size(), 1u);
  EXPECT_EQ(p.closings[0].label, "13-18, BRK2");
  const std::string gp = fig6_script(p);
  EXPECT_TRUE(has(gp, "set arrow from 2, graph 0 to 2, graph 1 nohead dashtype 2"));
  EXPECT_TRUE(has(gp, "set label 1 '13-18, BRK2' at 2, graph 0.97"));
  const Fig6Plot apart = fig6_plot(plant, s, {{1, 2.0}, {2, 5.0}}, 400.0);
  EXPECT_EQ(apart.closings.size(), 2u);
  // A reclosing from closings.csv (after a trip) gets a line of its own; the record of the
  // first closing itself adds none.
  ClosingRecord first, again;
  first.breaker_id = again.breaker_id = 1;
  first.sim_time_s = 2.0;
  again.sim_time_s = 7.5;
  const Fig6Plot with_reclosing = fig6_plot(plant, s, {{1, 2.0}, {2, 5.0}}, 400.0, {first, again});
  ASSERT_EQ(with_reclosing.closings.size(), 3u);
  EXPECT_EQ(with_reclosing.closings[2].label, "13-18");
  EXPECT_EQ(with_reclosing.closings[2].time_s, 7.5);
}

TEST(Fig6Script, ShadesEachShortWithItsBusAndPhases) {
  Scenario s = testing::scenario(1, 1);
  ShortCircuitConfig f;
  f.bus = "60";
  f.phases = {true, false, false};
  f.grounded = true;
  f.window = {8'000'000'000, 8'100'000'000};
  s.faults.shorts.push_back(f);
  const Table plant = series({"ibr1_p_w"}, {{1}, {2}}, 20.0);
  const Fig6Plot p = fig6_plot(plant, s, {{1, 5.0}}, 400.0);
  ASSERT_EQ(p.shorts.size(), 1u);
  EXPECT_EQ(p.shorts[0].label, "short at 60 (ag)");
  const std::string gp = fig6_script(p);
  EXPECT_TRUE(has(gp, "set object 1 rect from 8, graph 0 to 8.0999999999999996, graph 1 behind"));
  EXPECT_TRUE(has(gp, "set label 2 'short at 60 (ag)' at 8.0999999999999996, graph 0.03"));  // after the closing's label 1
}

TEST(Fig6Script, AnEmptyPlantHasNothingToPlot) {
  EXPECT_THROW(fig6_plot(series({"ibr1_p_w"}, {}), testing::scenario(1, 0), {}, 400.0), std::runtime_error);
}

}  // namespace
}  // namespace nmg::results
