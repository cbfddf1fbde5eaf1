#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "nmg/core/input_error.h"
#include "nmg/results/report_text.h"
#include "nmg/results/run_folder.h"
#include "nmg/results/run_results.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

namespace fs = std::filesystem;
using testing::write_text;

// A stand-in-like run: two IBRs, one breaker closing at tick 2; agent 2 was
// killed mid-line (its last line is cut); relay 1 has no file.
void write_standin_folder(const std::string& dir) {
  write_text(dir + "/plant.csv",
             "tick,time_s,ibr1_p_w,ibr1_omega_rad_s,ibr1_theta_rad,ibr2_p_w,ibr2_omega_rad_s,ibr2_theta_rad,"
             "breakers_closed_mask,live_agents_mask,live_relays_mask\n"
             "0,0.000000,3e5,376.9,0.1,3.2e5,377.1,0.2,0,3,1\n"
             "1,0.011100,3.1e5,376.95,0.1,3.1e5,377.05,0.2,0,3,1\n"
             "2,0.022200,3.05e5,376.99,0.1,3.05e5,377,0.15,1,3,1\n"
             "3,0.033300,3.05e5,376.99111843077515,0.1,3.05e5,376.99111843077515,0.12,1,3,1\n");
  write_text(dir + "/agent1.csv",
             "tick,time_s,omega_secondary_rad_s,omega_cmd_rad_s,sync_local,sync\n"
             "0,0.000000,0,377,1,0\n1,0.011100,0,377,1,1\n2,0.022200,0,377,1,1\n3,0.033300,0,377,1,1\n");
  write_text(dir + "/agent2.csv",
             "tick,time_s,omega_secondary_rad_s,omega_cmd_rad_s,sync_local,sync\n"
             "0,0.000000,0,377,0,0\n1,0.011100,0,377,1,1\n2,0.0222");
}

// A temporary run folder holding the stand-in-like run.
struct StandinFolder {
  explicit StandinFolder(const std::string& name) : tmp(name) { write_standin_folder(tmp.path()); }
  testing::TempDir tmp;
};

Scenario standin_scenario() {
  Scenario s = testing::scenario(2, 1, "two MGs");
  s.time.control_period_ns = 11'100'000;
  return s;
}

ResultsOptions without_gnuplot() {
  ResultsOptions o;
  o.gnuplot = "/nonexistent/gnuplot";
  return o;
}

TEST(RunResults, WritesEveryOutputAndReportsAMissingGnuplotAsPlotError) {
  const StandinFolder folder("no_gnuplot");
  const std::string& dir = folder.tmp.path();
  write_text(dir + "/fig6.png", "an earlier run's figure");
  const RunResults r = write_run_results(dir, standin_scenario(), true, without_gnuplot());
  EXPECT_TRUE(fs::exists(dir + "/timeseries.csv"));
  EXPECT_TRUE(fs::exists(dir + "/comtrade/nmg.cfg"));
  EXPECT_TRUE(fs::exists(dir + "/comtrade/nmg.dat"));
  EXPECT_TRUE(fs::exists(dir + "/fig6.gp"));
  EXPECT_FALSE(fs::exists(dir + "/fig6.png"));  // not left over from the earlier run
  ASSERT_TRUE(r.summary_fields.contains("plot_error"));
  EXPECT_NE(r.summary_fields["plot_error"].get<std::string>().find("/nonexistent/gnuplot"), std::string::npos);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.written, (std::vector<std::string>{"timeseries.csv", "comtrade/nmg.cfg", "comtrade/nmg.dat",
                                                 "fig6.csv", "fig6.gp"}));
  EXPECT_EQ(r.summary_fields["breaker_close_time_s"]["1"], 0.0222);
  EXPECT_EQ(r.summary_fields["sync_time_s"]["1"], 0.0111);
  EXPECT_EQ(r.summary_fields["sync_time_s"]["2"], 0.0111);  // before agent 2's cut line
  EXPECT_TRUE(r.summary_fields["stable"].is_null());        // the stand-in records no voltage
  EXPECT_EQ(r.summary_fields["closings"], nlohmann::json::array());  // a run without closings.csv
  EXPECT_EQ(r.summary_fields["closings_total"], 0);
  EXPECT_EQ(r.summary_fields["closings_flagged"], 0);
}

TEST(RunResults, MergedTimeseriesHasEveryPlantRow) {
  const StandinFolder folder("merged");
  const std::string& dir = folder.tmp.path();
  write_run_results(dir, standin_scenario(), true, without_gnuplot());
  std::ifstream in(dir + "/timeseries.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u);  // the header and the plant's 4 rows
  EXPECT_TRUE(lines[0].ends_with(",agent2_omega_cmd_rad_s,agent2_sync_local,agent2_sync")) << lines[0];
  // Tick 3: agent 1's values, then agent 2's 4 empty fields (its row at tick 2 was cut).
  EXPECT_TRUE(lines[4].ends_with(",0,377,1,1,,,,")) << lines[4];
}

TEST(RunResults, WithoutPlotsWritesTheMetricsAndTimeseriesButNoFigureOrComtrade) {
  const StandinFolder folder("no_plots");
  const std::string& dir = folder.tmp.path();
  write_text(dir + "/fig6.png", "an earlier run's figure");
  ResultsOptions o = without_gnuplot();
  o.plots = false;
  const RunResults r = write_run_results(dir, standin_scenario(), true, o);
  EXPECT_EQ(r.written, std::vector<std::string>{"timeseries.csv"});
  EXPECT_TRUE(fs::exists(dir + "/timeseries.csv"));
  for (const char* f : {"fig6.csv", "fig6.gp", "fig6.png", "comtrade/nmg.cfg", "comtrade/nmg.dat"})
    EXPECT_FALSE(fs::exists(dir + "/" + f)) << f;
  EXPECT_FALSE(r.summary_fields.contains("plot_error"));  // not drawn on purpose: not an error
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.summary_fields["breaker_close_time_s"]["1"], 0.0222);  // the metrics as with plots
}

TEST(RunResults, DrawsFig6WithGnuplot) {
  if (!fs::exists("/usr/bin/gnuplot")) GTEST_SKIP() << "no /usr/bin/gnuplot (scripts/install_deps.sh installs it)";
  const StandinFolder folder("gnuplot");
  const std::string& dir = folder.tmp.path();
  const RunResults r = write_run_results(dir, standin_scenario(), true);
  ASSERT_FALSE(r.summary_fields.contains("plot_error")) << r.summary_fields["plot_error"];
  EXPECT_EQ(r.written.back(), "fig6.png");
  // PNG signature, then the IHDR chunk: width and height, big-endian.
  std::ifstream png(dir + "/fig6.png", std::ios::binary);
  unsigned char head[24] = {};
  png.read(reinterpret_cast<char*>(head), sizeof head);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(head + 1), 3), "PNG");
  const auto be32 = [&](int at) { return head[at] << 24 | head[at + 1] << 16 | head[at + 2] << 8 | head[at + 3]; };
  EXPECT_EQ(be32(16), 1600);
  EXPECT_EQ(be32(20), 2000);
}

TEST(RunResults, MalformedOrMissingPlantIsAnInputErrorNamingTheFile) {
  const StandinFolder folder("malformed");
  const std::string& dir = folder.tmp.path();
  write_text(dir + "/plant.csv", "tick,time_s,ibr1_p_w\n0,0,1\n1,0.0111,oops\n");
  try {
    write_run_results(dir, standin_scenario(), true, without_gnuplot());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + "/plant.csv");
    EXPECT_EQ(e.field(), "line 3");
  }
  fs::remove(dir + "/plant.csv");
  EXPECT_THROW(write_run_results(dir, standin_scenario(), true, without_gnuplot()), InputError);
}

TEST(ReportText, ShowsVerdictTimesAndFiles) {
  const StandinFolder folder("report");
  const std::string& dir = folder.tmp.path();
  const RunResults r = write_run_results(dir, standin_scenario(), true, without_gnuplot());
  const std::string text = report_text(standin_scenario(), r.metrics, r.closings, "completed", r.written, r.warnings);
  EXPECT_NE(text.find("two MGs: completed\n"), std::string::npos) << text;
  EXPECT_NE(text.find("stable: cannot be judged; v_dev_pu_max_final is not available"), std::string::npos) << text;
  EXPECT_NE(text.find("sync (s):  IBR1 0.0111  IBR2 0.0111"), std::string::npos) << text;
  EXPECT_NE(text.find("breaker closed (s):  BRK1 0.0222"), std::string::npos) << text;
  EXPECT_NE(text.find("all breakers closed: 0.0222 s"), std::string::npos) << text;
  EXPECT_NE(text.find("p_share_error n/a"), std::string::npos) << text;
  EXPECT_NE(text.find("wrote: timeseries.csv, comtrade/nmg.cfg"), std::string::npos) << text;
  EXPECT_NE(text.find("warning: fig6.png not drawn"), std::string::npos) << text;
}

}  // namespace
}  // namespace nmg::results
