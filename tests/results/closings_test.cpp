// closings.csv as the plant writes it (docs/outputs.md), read back into
// summary.json, the report and errors that name the file and the line.
#include <cmath>

#include <gtest/gtest.h>

#include "nmg/core/input_error.h"
#include "nmg/results/closings.h"
#include "nmg/results/report_text.h"
#include "nmg/results/run_folder.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::write_text;

const std::string kHeader =
    "breaker_id,tick,sim_time_s,mg_a,mg_b,cluster_rating_va,angle_a_deg,angle_b_deg,angle_c_deg,slip_hz,dv_a_pct,"
    "dv_b_pct,dv_c_pct,angle_pos_seq_deg,dv_pos_seq_pct,peak_current_a,settled_current_a,inrush_ratio,p_swing_max_w,window_s,ieee1547_max_slip_hz,"
    "ieee1547_max_dv_pct,ieee1547_max_angle_deg,ieee1547_ok,table1_ok,flags\n";
// Breaker 1 closes cleanly at tick 291; breaker 2, a two-pole breaker (no pole c), at
// tick 397 with too large an angle and slip; breaker 3 under a stand-in plant (no currents).
const std::string kRows =
    "1,291,3.2301000000000002,1,2,2000000,1.5,-2.25,1.75,0.012,0.5,-0.75,0.25,0.375,-0.125,812.5,402,2.0211442786069651,"
    "15000,0.10000000000000001,0.3,3,20,1,1,\n"
    "2,397,4.4066999999999998,3,2,3000000,-12.5,-11,nan,-0.35,1.25,1,nan,nan,nan,2400,600,4,85000.5,0.1,0.3,3,20,0,0,"
    "ieee1547:angle;ieee1547:slip;table1:slip\n"
    "3,450,4.9950000000000001,4,5,1000000,0.5,0.5,0.5,0.001,0.1,0.1,0.1,0.5,0.1,nan,nan,nan,nan,0.1,0.3,3,20,1,1,\n";

std::vector<ClosingRecord> parsed(const std::string& text) { return parse_closings(text, "run/closings.csv"); }

TEST(Closings, ReadsEveryFieldNanAsNotMeasured) {
  const std::vector<ClosingRecord> c = parsed(kHeader + kRows);
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c[0].breaker_id, 1);
  EXPECT_EQ(c[0].tick, 291);
  EXPECT_EQ(c[0].sim_time_s, 3.2301000000000002);
  EXPECT_EQ(c[0].mg_a, 1);
  EXPECT_EQ(c[0].mg_b, 2);
  EXPECT_EQ(c[0].cluster_rating_va, 2e6);
  EXPECT_EQ(c[0].angle_deg, (std::array<double, 3>{1.5, -2.25, 1.75}));
  EXPECT_EQ(c[0].slip_hz, 0.012);
  EXPECT_EQ(c[0].dv_pct, (std::array<double, 3>{0.5, -0.75, 0.25}));
  EXPECT_EQ(c[0].angle_pos_seq_deg, 0.375);
  EXPECT_EQ(c[0].dv_pos_seq_pct, -0.125);
  EXPECT_EQ(c[0].peak_current_a, 812.5);
  EXPECT_EQ(c[0].settled_current_a, 402);
  EXPECT_EQ(c[0].inrush_ratio, 2.0211442786069651);
  EXPECT_EQ(c[0].p_swing_max_w, 15000);
  EXPECT_EQ(c[0].window_s, 0.1);
  EXPECT_EQ(c[0].ieee1547_max_slip_hz, 0.3);
  EXPECT_EQ(c[0].ieee1547_max_dv_pct, 3);
  EXPECT_EQ(c[0].ieee1547_max_angle_deg, 20);
  EXPECT_TRUE(c[0].ieee1547_ok && c[0].table1_ok && !c[0].flagged());
  EXPECT_TRUE(c[0].flags.empty());
  EXPECT_TRUE(std::isnan(c[1].angle_deg[2]));
  EXPECT_EQ(c[1].max_abs_angle_deg(), 12.5);  // over the measured poles
  EXPECT_EQ(c[1].max_abs_dv_pct(), 1.25);
  EXPECT_TRUE(c[1].flagged());
  EXPECT_EQ(c[1].flags, (std::vector<std::string>{"ieee1547:angle", "ieee1547:slip", "table1:slip"}));
  EXPECT_TRUE(std::isnan(c[2].peak_current_a));
}

TEST(Closings, HeaderOnlyEmptyOrCutFileHoldsNoClosings) {
  EXPECT_TRUE(parsed(kHeader).empty());
  EXPECT_TRUE(parsed("").empty());
  EXPECT_TRUE(parsed("breaker_id,tick,sim_ti").empty());  // the plant was killed writing its header
  // A last row without its newline (killed mid-write) is dropped.
  EXPECT_EQ(parsed(kHeader + kRows + "4,500,5.5,1,2,20").size(), 3u);
}

TEST(Closings, SummaryFieldsHoldEveryRowTheCountsAndTheWorst) {
  const nlohmann::json j = closings_to_json(parsed(kHeader + kRows));
  ASSERT_EQ(j["closings"].size(), 3u);
  const nlohmann::json& second = j["closings"][1];
  EXPECT_EQ(second.size(), 26u);  // every column of the file
  EXPECT_EQ(second["breaker_id"], 2);
  EXPECT_EQ(second["tick"], 397);
  EXPECT_EQ(second["angle_a_deg"], -12.5);
  EXPECT_TRUE(second["angle_c_deg"].is_null());
  EXPECT_TRUE(second["dv_c_pct"].is_null());
  EXPECT_EQ(second["ieee1547_ok"], false);
  EXPECT_EQ(second["table1_ok"], false);
  EXPECT_EQ(second["flags"], (nlohmann::json{"ieee1547:angle", "ieee1547:slip", "table1:slip"}));
  EXPECT_EQ(j["closings"][0]["flags"], nlohmann::json::array());
  EXPECT_TRUE(j["closings"][2]["peak_current_a"].is_null());
  EXPECT_EQ(j["closings_total"], 3);
  EXPECT_EQ(j["closings_flagged"], 1);
  EXPECT_EQ(j["closings_failed_ieee1547"], 1);
  EXPECT_EQ(j["closings_failed_table1"], 1);
  const nlohmann::json& worst = j["closings_worst"];
  EXPECT_EQ(worst["max_abs_angle_deg"], 12.5);
  EXPECT_EQ(worst["max_abs_slip_hz"], 0.35);
  EXPECT_EQ(worst["max_abs_dv_pct"], 1.25);
  EXPECT_EQ(worst["max_inrush_ratio"], 4.0);  // breaker 3's NaN is not measured, not the worst
  EXPECT_EQ(worst["max_p_swing_w"], 85000.5);
}

TEST(Closings, NoClosingsGiveZeroCountsAndNullWorst) {
  const nlohmann::json j = closings_to_json({});
  EXPECT_EQ(j["closings"], nlohmann::json::array());
  EXPECT_EQ(j["closings_total"], 0);
  EXPECT_EQ(j["closings_flagged"], 0);
  EXPECT_EQ(j["closings_failed_ieee1547"], 0);
  EXPECT_EQ(j["closings_failed_table1"], 0);
  EXPECT_TRUE(j["closings_worst"]["max_abs_angle_deg"].is_null());
  EXPECT_TRUE(j["closings_worst"]["max_inrush_ratio"].is_null());
}

// The InputError of parsing `text`: its field (the line) and problem.
std::pair<std::string, std::string> error_of(const std::string& text) {
  try {
    parsed(text);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "run/closings.csv");
    return {e.field(), e.problem()};
  }
  ADD_FAILURE() << "no error for: " << text;
  return {};
}

TEST(Closings, MalformedFileNamesTheFileAndTheLine) {
  const std::string good = kRows.substr(0, kRows.find('\n') + 1);
  EXPECT_EQ(error_of(kHeader + good + "2,397,4.4,3,2\n"),
            (std::pair<std::string, std::string>{"line 3", "5 fields where the header has 26"}));
  std::string not_a_number = good;
  not_a_number.replace(not_a_number.find("812.5"), 5, "8x2");
  EXPECT_EQ(error_of(kHeader + not_a_number),
            (std::pair<std::string, std::string>{"line 2", "field 16 '8x2' is not a number"}));
  std::string fractional_id = good;
  fractional_id.replace(0, 1, "1.5");
  EXPECT_EQ(error_of(kHeader + fractional_id).second, "field 1 '1.5' is not a whole number from 0 to 65535");
  std::string bad_verdict = good;
  bad_verdict.replace(bad_verdict.find(",1,1,\n"), 6, ",1,yes,\n");
  EXPECT_EQ(error_of(kHeader + bad_verdict),
            (std::pair<std::string, std::string>{"line 2", "field 25 'yes' is not 0 or 1"}));
  std::string no_slip = kHeader;
  no_slip.replace(no_slip.find(",slip_hz"), 8, ",slip");
  EXPECT_EQ(error_of(no_slip), (std::pair<std::string, std::string>{"line 1", "column 'slip_hz' is missing from the header"}));
}

TEST(Closings, RunFolderReadsThemWhenPresent) {
  const testing::TempDir tmp("closings_folder");
  write_text(tmp.path() + "/plant.csv", "tick,time_s,breakers_closed_mask\n0,0,0\n");
  const Scenario s = testing::scenario(1, 3);
  EXPECT_TRUE(load_run_tables(tmp.path(), s).closings.empty());  // an old run: no closings.csv
  write_text(tmp.path() + "/closings.csv", kHeader + kRows);
  EXPECT_EQ(load_run_tables(tmp.path(), s).closings.size(), 3u);
  write_text(tmp.path() + "/closings.csv", kHeader + "1,2\n");
  try {
    load_run_tables(tmp.path(), s);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), tmp.path() + "/closings.csv");
    EXPECT_EQ(e.field(), "line 2");
  }
}

TEST(Closings, ReportShowsOneLinePerClosingWithItsVerdict) {
  Scenario s = testing::scenario(3, 3);
  s.breakers[1].name = "13-152";
  const std::string text = closings_text(s, parsed(kHeader + kRows));
  EXPECT_NE(text.find("breaker"), std::string::npos) << text;
  EXPECT_NE(text.find("inrush  verdict\n"), std::string::npos) << text;
  // Breaker 1: time, max |angle|, slip, max |dv|, peak current, inrush ratio.
  EXPECT_NE(text.find("  BRK1             3.2301        2.25      0.012     0.75      812.5 2.02114  ok\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("13-152"), std::string::npos) << text;
  EXPECT_NE(text.find("FLAGGED ieee1547:angle, ieee1547:slip, table1:slip\n"), std::string::npos) << text;
  EXPECT_NE(text.find("n/a"), std::string::npos) << text;  // breaker 3's currents
  EXPECT_EQ(closings_text(s, {}), "  closings: none recorded\n");
}

}  // namespace
}  // namespace nmg::results
