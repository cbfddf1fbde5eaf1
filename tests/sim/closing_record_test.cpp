// The closing record's verdict against IEEE 1547-2018 Table 5 (the limits by
// aggregate DER rating, as the standard tabulates them) and against what the
// paper's Table I implies across a breaker.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "nmg/sim/closing_record.h"
#include "nmg/recording/closings_file.h"

namespace nmg::sim {
namespace {

ClosingMeasurement closing(double angle_deg, double slip_hz, double dv_pct) {
  ClosingMeasurement m;
  m.breaker_id = 3;
  m.angle_diff_deg = {angle_deg, angle_deg - 0.5, angle_deg + 0.5};
  m.slip_hz = slip_hz;
  m.voltage_diff_pct = {dv_pct, dv_pct, dv_pct};
  m.peak_current_a = 300.0;
  m.settled_current_a = 100.0;
  m.p_swing_w = {{1, 5e4}, {2, -8e4}, {7, 9e5}};
  m.window_ns = kClosingWindowNs;
  return m;
}

ClosingContext cluster_of(double rating_va) {
  return {.breaker_id = 3, .tick = 270, .mg_a = 2, .mg_b = 3, .cluster_rating_va = rating_va,
          .cluster_ibrs = {1, 2, 3}, .table1 = table1_limits_across_breaker(0.01, 1.0, 2.5)};
}

TEST(ClosingLimits, Ieee1547Table5ByAggregateRating) {
  const ClosingLimits small = ieee1547_sync_limits(500e3);
  EXPECT_EQ(small.max_slip_hz, 0.3);
  EXPECT_EQ(small.max_voltage_diff_pct, 10.0);
  EXPECT_EQ(small.max_angle_deg, 20.0);
  const ClosingLimits mid = ieee1547_sync_limits(1500e3);
  EXPECT_EQ(mid.max_slip_hz, 0.2);
  EXPECT_EQ(mid.max_voltage_diff_pct, 5.0);
  EXPECT_EQ(mid.max_angle_deg, 15.0);
  const ClosingLimits large = ieee1547_sync_limits(2e6);  // two of the paper's 1 MVA IBRs
  EXPECT_EQ(large.max_slip_hz, 0.1);
  EXPECT_EQ(large.max_voltage_diff_pct, 3.0);
  EXPECT_EQ(large.max_angle_deg, 10.0);
}

TEST(ClosingLimits, TableOneAcrossABreakerIsTwiceEachSidesTolerance) {
  const ClosingLimits t = table1_limits_across_breaker(0.01, 1.0, 2.5);
  EXPECT_DOUBLE_EQ(t.max_slip_hz, 0.02);
  EXPECT_DOUBLE_EQ(t.max_voltage_diff_pct, 2.0);
  EXPECT_DOUBLE_EQ(t.max_angle_deg, 2.5);
}

TEST(ClosingVerdict, ASynchronousClosingPassesBoth) {
  const ClosingRecord r = judge_closing(closing(1.0, 0.005, 0.5), cluster_of(3e6));
  EXPECT_TRUE(r.ieee1547_ok);
  EXPECT_TRUE(r.table1_ok);
  EXPECT_TRUE(r.flags.empty());
  EXPECT_DOUBLE_EQ(r.inrush_ratio, 3.0);
  EXPECT_DOUBLE_EQ(r.p_swing_max_w, 8e4);  // IBR 7 is not in the cluster
}

TEST(ClosingVerdict, AnOutOfPhaseClosingIsFlaggedByTheWorstPole) {
  // 9.8 deg on pole a, 10.3 on pole c: over IEEE 1547's 10 deg above 1500 kVA.
  const ClosingRecord r = judge_closing(closing(9.8, 0.005, 0.5), cluster_of(3e6));
  EXPECT_FALSE(r.ieee1547_ok);
  EXPECT_FALSE(r.table1_ok);
  EXPECT_EQ(r.flags, (std::vector<std::string>{"ieee1547:angle", "table1:angle"}));
  // A smaller cluster is allowed 15 deg by the standard, not by Table I.
  const ClosingRecord small = judge_closing(closing(9.8, 0.005, 0.5), cluster_of(1e6));
  EXPECT_TRUE(small.ieee1547_ok);
  EXPECT_FALSE(small.table1_ok);
}

TEST(ClosingVerdict, SlipAndVoltageAreJudgedToo) {
  const ClosingRecord r = judge_closing(closing(0.0, -0.03, 2.5), cluster_of(3e6));
  EXPECT_TRUE(r.ieee1547_ok);
  EXPECT_EQ(r.flags, (std::vector<std::string>{"table1:slip", "table1:voltage"}));
}

TEST(ClosingVerdict, WhatIsNotMeasuredNeverFails) {
  ClosingMeasurement m;  // every figure NaN
  m.breaker_id = 1;
  const ClosingRecord r = judge_closing(m, cluster_of(3e6));
  EXPECT_FALSE(r.flagged());
  EXPECT_TRUE(std::isnan(r.inrush_ratio));
  EXPECT_TRUE(std::isnan(r.p_swing_max_w));
}

TEST(ClosingsFile, ARowHasEveryHeaderFieldAndNanForTheUnmeasured) {
  ClosingMeasurement m = closing(12.0, 0.0, 0.0);
  m.angle_diff_deg[2] = ClosingMeasurement::kNotMeasured;  // a two-pole breaker
  const std::string row = recording::closings_row(judge_closing(m, cluster_of(3e6)), ControlClock{11'100'000});
  const auto fields = [](const std::string& line) { return std::count(line.begin(), line.end(), ',') + 1; };
  EXPECT_EQ(fields(row), fields(recording::closings_header()));
  std::vector<std::string> f;
  for (std::size_t at = 0, next; at <= row.size(); at = next + 1) {
    next = std::min(row.find(',', at), row.size());
    f.push_back(row.substr(at, next - at));
  }
  EXPECT_EQ(f[0], "3");
  EXPECT_EQ(f[1], "270");
  EXPECT_DOUBLE_EQ(std::stod(f[2]), 2.997);
  EXPECT_EQ(f[5], "3000000");
  EXPECT_EQ(f[6], "12");
  EXPECT_EQ(f[7], "11.5");
  EXPECT_EQ(f[8], "nan");
  EXPECT_EQ(row.substr(row.size() - std::string(",0,0,ieee1547:angle;table1:angle").size()),
            ",0,0,ieee1547:angle;table1:angle");
}

}  // namespace
}  // namespace nmg::sim
