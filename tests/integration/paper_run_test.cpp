// The paper's case end to end over Fast DDS: the EMT plant, seven paper agents and six
// paper relays as 15 processes, on a shortened horizon (averaged inverters).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <sstream>
#include <vector>

#include "nmg_process.h"

namespace nmg::test {
namespace {

// The averaged variant, extended in the test folder with its horizon and an absolute feeder path.
// `emt_extra`: more fields of plant.emt, as "key: value, ...".
std::string averaged_paper_scenario(const std::string& name, const std::string& duration,
                                    const std::string& emt_extra = "") {
  return scenario_extending(source_path("configs/ieee123_nmg7_averaged.yaml"), name + ".yaml",
                            "time: {duration_s: " + duration + "}\nplant: {emt: {feeder: " +
                                source_path("configs/ieee123/IEEE123Master.dss") +
                                (emt_extra.empty() ? "" : ", " + emt_extra) + "}}");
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
  // With raw waveforms of MG1's PCC bus over the last 0.5 s, every 50th 20 us step (1 ms).
  // Without tie voltage matching, which would move the PCCs off V* for the open ties, so
  // that the islands' power can be checked against the served load at V* below.
  const std::string scenario = scenario_extending(
      averaged_paper_scenario("paper_short_base", "2.5",
                              "waveforms: {nodes: [\"8\"], every_n_steps: 50, from_s: 2.0}"),
      "paper_short.yaml", "agents: {paper: {tie_matching: {enabled: false}}}");
  const std::string dds = fresh_dir("paper_dds"), ref = fresh_dir("paper_ref");
  const Finished run = run_nmg({"run", scenario, "--out", dds, "--quiet"}, std::chrono::seconds(200));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string f : {"plant", "agent1", "agent4", "agent7", "relay1", "relay6", "waveforms"}) {
    EXPECT_EQ(first_difference(dds + "/" + f + ".csv", ref + "/" + f + ".csv"), "") << f << ".csv";
  }
  // 2.0 s to the last tick's end (225 ticks of 11.1 ms = 2.4975 s), one row per ms.
  const auto waves = csv_rows(dds + "/waveforms.csv");
  EXPECT_EQ(waves.front(), "time_s,v_8.1,v_8.2,v_8.3");
  EXPECT_EQ(waves.size(), 1u + 498u);
  EXPECT_EQ(waves[1].substr(0, 12), "2.000000000,");
  // Black start done: every island formed at f* = 60 Hz and near V* (paper Table II). The
  // breakers are still open at 2.5 s, so each inverter carries its own microgrid, and the EMT
  // agrees with a second method: P* and Q* are the served load of the phasor power flow of
  // the same circuit at V* (nmg served-load), so P = P* and Q = Q* up to the EMT's small
  // remaining voltage error (0.1-0.4 % below V* at 2.5 s).
  const double v_star = 480.0 * std::numbers::sqrt2 / std::numbers::sqrt3;
  const double s_rated_va = 1e6;
  for (int i = 1; i <= 7; ++i) {
    const std::string p = "ibr" + std::to_string(i) + "_", agent = dds + "/agent" + std::to_string(i) + ".csv";
    EXPECT_NEAR(last_value(dds + "/plant.csv", p + "f_hz"), 60.0, 0.01) << "IBR" << i;
    EXPECT_NEAR(last_value(dds + "/plant.csv", p + "v_peak_v") / v_star, 1.0, 0.01) << "IBR" << i;
    EXPECT_NEAR(last_value(dds + "/plant.csv", p + "p_w") / last_value(agent, "p_star_w"), 1.0, 0.015) << "IBR" << i;
    EXPECT_NEAR(last_value(dds + "/plant.csv", p + "q_var") - last_value(agent, "q_star_var"), 0.0, 0.01 * s_rated_va)
        << "IBR" << i;
  }
  const auto summary = read_json(dds + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["processes_lost"].empty());
}

// Issue 5's reduced CI case: the paper's whole sequence (black start, sync, all six
// closings) with averaged inverters, judged by the run's own summary against the paper's
// criteria (Sec. IV): 60 Hz within 0.01 Hz and V within 5 % of V* after connection.
// The paper's criteria on a finished run's summary.
void expect_paper_criteria(const nlohmann::json& s) {
  ASSERT_TRUE(s["completed"].get<bool>());
  for (const auto& [id, t] : s["breaker_close_time_s"].items()) EXPECT_FALSE(t.is_null()) << "breaker " << id;
  ASSERT_FALSE(s["all_breakers_closed_time_s"].is_null());
  double first_close_s = 1e9;
  for (const auto& [id, t] : s["breaker_close_time_s"].items()) first_close_s = std::min(first_close_s, t.get<double>());
  EXPECT_LE(first_close_s, 4.0);                                   // issue 5: the first by 4 s
  EXPECT_LE(s["all_breakers_closed_time_s"].get<double>(), 9.0);  // a second of steady state after it
  EXPECT_LE(s["freq_dev_hz_final"].get<double>(), 0.01);
  EXPECT_LE(s["v_dev_pu_max_after_connection"].get<double>(), 0.05);
  EXPECT_LE(s["p_share_error"].get<double>(), 0.02);
  EXPECT_TRUE(s["stable"].get<bool>());
}

TEST(PaperRun, TheAveragedCaseClosesEveryBreakerAndSettlesAt60Hz) {
  const std::string out = fresh_dir("paper_full");
  const Finished run =
      run_nmg({"run", averaged_paper_scenario("paper_full", "10.0"), "--out", out, "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto s = read_json(out + "/summary.json");
  expect_paper_criteria(s);

  // The events say when each stage happened: every soft start done on the first tick at or
  // after 0.5 s (paper Sec. IV), and every closing commanded by its relay on the tick the
  // plant closed it, after the sync flags of the IBRs on its sides rose.
  std::map<std::string, double> soft_start_done, close_commanded, closed;
  std::set<std::string> sync_rose;
  for (const std::string& row : csv_rows(out + "/events.csv")) {
    std::vector<std::string> f;
    std::stringstream line(row);
    for (std::string cell; std::getline(line, cell, ',');) f.push_back(cell);
    if (f.size() < 6 || f[0] == "sim_time_s") continue;
    const double t = std::stod(f[0]);
    if (f[4] == "soft_start_done") soft_start_done[f[3]] = t;
    if (f[4] == "sync_rose") sync_rose.insert(f[5]);
    if (f[4] == "close_commanded") close_commanded[f[5]] = t;
    if (f[4] == "breaker_closed") closed[f[5].substr(0, f[5].find(':'))] = t;  // "breaker 3: <record>"
  }
  EXPECT_EQ(soft_start_done.size(), 7u);
  for (const auto& [agent, t] : soft_start_done) {
    EXPECT_GE(t, 0.5) << agent;
    EXPECT_LT(t, 0.5 + 0.0111) << agent;
  }
  EXPECT_EQ(closed.size(), 6u);
  for (const auto& [breaker, t] : closed) EXPECT_EQ(close_commanded[breaker], t) << breaker;
  EXPECT_EQ(sync_rose.size(), 7u);  // every IBR's second-stage flag rose at least once

  // Every closing is recorded, in phase, without slip and with every pole's voltage within
  // IEEE 1547-2018 Table 5 (above 1500 kVA: 10 deg, 0.1 Hz, 3 %); ClosingRecordRun shows
  // such a check can fail, and the tests below that the voltages fail it without matching.
  ASSERT_EQ(s["closings_total"].get<int>(), 6);
  for (const auto& c : s["closings"]) {
    for (const char* pole : {"angle_a_deg", "angle_b_deg", "angle_c_deg"}) {
      EXPECT_LT(std::abs(c[pole].get<double>()), 10.0) << "breaker " << c["breaker_id"] << " " << pole;
    }
    for (const char* pole : {"dv_a_pct", "dv_b_pct", "dv_c_pct"}) {
      EXPECT_LT(std::abs(c[pole].get<double>()), 3.0) << "breaker " << c["breaker_id"] << " " << pole;
    }
    EXPECT_LT(std::abs(c["slip_hz"].get<double>()), 0.1) << "breaker " << c["breaker_id"];
    // Tie voltage matching (docs/control.md) brings the tie ends' V1 together: within
    // IEEE 1547's 3 % by far.
    EXPECT_LT(std::abs(c["dv_pos_seq_pct"].get<double>()), 1.0) << "breaker " << c["breaker_id"];
    EXPECT_TRUE(c["ieee1547_ok"].get<bool>()) << "breaker " << c["breaker_id"];
  }
  EXPECT_EQ(s["closings_failed_ieee1547"].get<int>(), 0);
}

// The largest per-pole and positive-sequence voltage differences over a run's closings, %.
struct WorstVoltageDifference {
  double pole_pct = 0.0, v1_pct = 0.0;
};
WorstVoltageDifference worst_voltage_difference(const nlohmann::json& summary) {
  WorstVoltageDifference w;
  for (const auto& c : summary["closings"]) {
    w.v1_pct = std::max(w.v1_pct, std::abs(c["dv_pos_seq_pct"].get<double>()));
    for (const char* pole : {"dv_a_pct", "dv_b_pct", "dv_c_pct"})
      w.pole_pct = std::max(w.pole_pct, std::abs(c[pole].get<double>()));
  }
  return w;
}

// The negative control of the per-pole figures above: positive-sequence matching alone
// matches every tie's V1 but leaves a pole of 72-76 (MG5-MG6) more than 3 % apart, the
// difference of the two ends' unbalance (docs/results.md, "Closing records": 4.3 %).
TEST(PaperRun, WithoutUnbalanceMatchingATiePoleClosesMoreThanThreePercentApart) {
  const std::string v1_only =
      scenario_extending(averaged_paper_scenario("v1_only_base", "7.0"), "v1_only.yaml",
                         "agents: {paper: {tie_matching: {match_unbalance: false}}}");
  const std::string out = fresh_dir("v1_only");
  const Finished run = run_nmg({"run", v1_only, "--out", out, "--in-process", "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto s = read_json(out + "/summary.json");
  ASSERT_EQ(s["closings_total"].get<int>(), 6);
  const WorstVoltageDifference w = worst_voltage_difference(s);
  EXPECT_LT(w.v1_pct, 1.0);
  EXPECT_GT(w.pole_pct, 3.0);
}

// The negative control of the V1 figure above: the paper's scheme as published (no tie
// matching, no voltage check across the breaker) closes a tie whose ends differ by more
// than IEEE 1547's 3 % in positive sequence (72-76, MG5-MG6: 4.2 %), with every PCC at V*.
TEST(PaperRun, WithoutTieMatchingATieClosesWithItsEndsMoreThanThreePercentApart) {
  const std::string published = scenario_extending(
      averaged_paper_scenario("as_published_base", "6.0"), "as_published.yaml",
      "agents: {paper: {tie_matching: {enabled: false}}}\n"
      "relays: {paper: {tie_voltage_check: {max_difference_percent: 0}}}");
  const std::string out = fresh_dir("as_published");
  const Finished run = run_nmg({"run", published, "--out", out, "--in-process", "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto s = read_json(out + "/summary.json");
  ASSERT_EQ(s["closings_total"].get<int>(), 6);
  EXPECT_GT(worst_voltage_difference(s).v1_pct, 3.0);
}

// Issue 4: the islanded setpoints learnt over the consensus topic alone, relayed hop by
// hop, reach every member of each cluster before it forms, so the run is the one with the
// setpoints preloaded from the scenario, tick for tick.
TEST(PaperRun, SetpointsRelayedOverConsensusGiveTheSameRunAsPreloadedOnes) {
  const std::string preloaded = fresh_dir("setpoints_scenario"), relayed = fresh_dir("setpoints_consensus");
  const std::string base = averaged_paper_scenario("setpoints_base", "10.0");
  const std::string from_consensus =
      scenario_extending(base, "setpoints_consensus.yaml", "agents: {paper: {setpoints_from: consensus}}");
  ASSERT_EQ(run_nmg({"run", base, "--out", preloaded, "--in-process", "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_nmg({"run", from_consensus, "--out", relayed, "--in-process", "--quiet"}).exit_code, 0);
  EXPECT_EQ(first_difference(preloaded + "/plant.csv", relayed + "/plant.csv"), "");
  EXPECT_LE(read_json(relayed + "/summary.json")["p_share_error"].get<double>(), 0.02);
}

// Negative-sequence regulation (docs/inverter.md) at the strongest setting measured stable
// keeps the whole sequence within the paper's criteria (in-process: the same run).
TEST(PaperRun, WithNegativeSequenceRegulationTheAveragedCaseStillMeetsThePapersCriteria) {
  const std::string out = fresh_dir("paper_negative_sequence");
  const std::string scenario = averaged_paper_scenario(
      "paper_negative_sequence", "10.0", "inverter: {negative_sequence_gain: 5, negative_sequence_quality: 10}");
  const Finished run = run_nmg({"run", scenario, "--out", out, "--in-process", "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  expect_paper_criteria(read_json(out + "/summary.json"));
}

// Eq. (7)'s trade-off (docs/results.md, "Reactive power sharing"; scripts/q_tradeoff_sweep.sh):
// a larger b-term weight shares Q more equally at the cost of voltages further from V*, and
// no IBR absorbs reactive power in either case. Two 30 s in-process runs (about 15-25 s of
// wall time each on the 2-core machine): the default b_gain_v = 1 and b_gain_v = 5 (xi = 0.05),
// 30 s because at b = 5 the last breaker closes at 9.7 s. The runs are deterministic; the
// tolerances leave room for model changes, sized from the sweep of 2026-12-17 (30 s):
//   b = 1: q_share_error 0.224, v_dev_pu_max_final 0.0097, smallest IBR Q 76 kvar
//   b = 5: q_share_error 0.095, v_dev_pu_max_final 0.0152, smallest IBR Q 139 kvar,
//          v_dev_pu_max_after_connection 0.017, all breakers closed at 9.72 s
// so q_share_error must at least fall by 40 % (measured: by 58 %), the last-second voltage
// deviation must rise by at least 0.3 % of V* (measured: 0.55 %), and the circulating Q,
// exactly 0 while every IBR exports, must stay below 1 kvar (0.1 % of a rating), which
// any IBR absorbing as much as 2 kvar would break.
TEST(PaperRun, ALargerEq7SharingGainSharesReactivePowerBetterAtTheCostOfVoltage) {
  const std::string base = averaged_paper_scenario("q_tradeoff_b1", "30.0");
  const std::string b5 = scenario_extending(base, "q_tradeoff_b5.yaml", "agents: {paper: {dapi: {b_gain_v: 5}}}");
  const std::string out1 = fresh_dir("q_tradeoff_b1"), out5 = fresh_dir("q_tradeoff_b5");
  const Finished run1 = run_nmg({"run", base, "--out", out1, "--in-process", "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run1.exit_code, 0) << run1.stderr_text;
  const Finished run5 = run_nmg({"run", b5, "--out", out5, "--in-process", "--quiet"}, std::chrono::seconds(220));
  ASSERT_EQ(run5.exit_code, 0) << run5.stderr_text;
  const auto s1 = read_json(out1 + "/summary.json"), s5 = read_json(out5 + "/summary.json");
  expect_paper_criteria(s1);
  for (const auto* s : {&s1, &s5}) {
    ASSERT_TRUE((*s)["completed"].get<bool>());
    ASSERT_FALSE((*s)["all_breakers_closed_time_s"].is_null());
    EXPECT_TRUE((*s)["stable"].get<bool>());
    EXPECT_LE((*s)["v_dev_pu_max_after_connection"].get<double>(), 0.05);  // the paper's +-5 %
    EXPECT_LE((*s)["q_circulating_var"].get<double>(), 1e3);
  }
  EXPECT_LE(s5["q_share_error"].get<double>(), 0.6 * s1["q_share_error"].get<double>());
  EXPECT_GE(s5["v_dev_pu_max_final"].get<double>(), s1["v_dev_pu_max_final"].get<double>() + 0.003);
}

}  // namespace
}  // namespace nmg::test
