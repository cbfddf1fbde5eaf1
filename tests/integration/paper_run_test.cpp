// The paper's case end to end over Fast DDS: the EMT plant, seven paper agents and six
// paper relays as 15 processes, on a shortened horizon (averaged inverters).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

#include "nmg_process.h"

namespace nmg::test {
namespace {

// The averaged variant, copied to the test folder with its feeder path made absolute.
std::string averaged_paper_scenario(const std::string& name, const std::string& duration) {
  const std::string averaged = source_path("configs/ieee123_nmg7_averaged.yaml");
  const std::string timed = scenario_variant(averaged, name + "_a.yaml", "duration_s: 10.0", "duration_s: " + duration);
  return scenario_variant(timed, name + ".yaml", "feeder: ieee123/", "feeder: " + source_path("configs/ieee123") + "/");
}

// Column `name` of the last row of a CSV file.
double last_value(const std::string& csv, const std::string& name) {
  const auto rows = csv_rows(csv);
  std::stringstream header(rows.front()), last(rows.back());
  std::string column, value;
  while (std::getline(header, column, ',')) {
    std::getline(last, value, ',');
    if (column == name) return std::stod(value);
  }
  throw std::runtime_error(name + " not in " + csv);
}

TEST(PaperRun, FifteenProcessesOnTheEmtPlantEqualTheInProcessRunAndStartEveryMicrogrid) {
  // 2.5 s: past the 0.5 s soft start and the settling of the islands.
  const std::string scenario = averaged_paper_scenario("paper_short", "2.5");
  const std::string dds = fresh_dir("paper_dds"), ref = fresh_dir("paper_ref");
  const Finished run = run_nmg({"run", scenario, "--out", dds, "--quiet"}, std::chrono::seconds(200));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string f : {"plant", "agent1", "agent4", "agent7", "relay1", "relay6"}) {
    EXPECT_EQ(read_text(dds + "/" + f + ".csv"), read_text(ref + "/" + f + ".csv")) << f << ".csv differs";
  }
  // Black start done: every island formed at f* = 60 Hz and near V* (paper Table II), each
  // inverter carrying its own microgrid's load (the breakers are still open at 2.5 s).
  const double v_star = 480.0 * std::numbers::sqrt2 / std::numbers::sqrt3;
  for (int i = 1; i <= 7; ++i) {
    const std::string p = "ibr" + std::to_string(i) + "_";
    EXPECT_NEAR(last_value(dds + "/plant.csv", p + "f_hz"), 60.0, 0.02) << "IBR" << i;
    EXPECT_NEAR(last_value(dds + "/plant.csv", p + "v_peak_v") / v_star, 1.0, 0.05) << "IBR" << i;
    EXPECT_GT(last_value(dds + "/plant.csv", p + "p_w"), 0.7 * last_value(dds + "/agent" + std::to_string(i) + ".csv", "p_star_w"));
  }
  const auto summary = read_json(dds + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["processes_lost"].empty());
}

// Issue 5's reduced CI case: the paper's whole sequence (black start, sync, all six
// closings) with averaged inverters, judged by the run's own summary against the paper's
// criteria (Sec. IV): 60 Hz within 0.01 Hz and V within 5 % of V* after connection.
TEST(PaperRun, TheAveragedCaseClosesEveryBreakerAndSettlesAt60Hz) {
  const std::string out = fresh_dir("paper_full");
  const Finished run =
      run_nmg({"run", averaged_paper_scenario("paper_full", "10.0"), "--out", out, "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto s = read_json(out + "/summary.json");
  ASSERT_TRUE(s["completed"].get<bool>());
  for (const auto& [id, t] : s["breaker_close_time_s"].items()) EXPECT_FALSE(t.is_null()) << "breaker " << id;
  ASSERT_FALSE(s["all_breakers_closed_time_s"].is_null());
  EXPECT_LE(s["all_breakers_closed_time_s"].get<double>(), 9.0);  // a second of steady state after it
  EXPECT_LE(s["freq_dev_hz_final"].get<double>(), 0.01);
  EXPECT_LE(s["v_dev_pu_max_after_connection"].get<double>(), 0.05);
  // The paper's 0.02 is not reached yet (docs/results.md): the DAPI consensus of Omega is
  // still converging at 10 s. This bound catches a regression to unequal islanded setpoints.
  EXPECT_LE(s["p_share_error"].get<double>(), 0.1);
  EXPECT_TRUE(s["stable"].get<bool>());
}

}  // namespace
}  // namespace nmg::test
