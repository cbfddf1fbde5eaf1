// The closing record can fail: with the sync check opened wide (Table I limits
// far past the paper's, no phase consensus, no DAPI, no tie matching or voltage
// check across the breaker, so every PCC stays at V*) and IBR 3 told to carry
// 300 kW less than its microgrid's load, MG3 runs off-nominal and breaker 3
// (18-135) closes tens of degrees out of phase. Its record must say so, and
// its slip must be the droop's, m (P - P*) / 2 pi, an independent figure.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nmg_process.h"

namespace nmg::test {
namespace {

std::string out_of_phase_scenario() {
  return scenario_extending(source_path("configs/ieee123_nmg7_averaged.yaml"), "out_of_phase.yaml",
                            "time: {duration_s: 4.0}\n"
                            "plant: {emt: {feeder: " + source_path("configs/ieee123/IEEE123Master.dss") + "}}\n"
                            "ibrs:\n"
                            "  - {id: 1, p_star_kw: 380.4, q_star_kvar: 210.4}\n"
                            "  - {id: 2, p_star_kw: 344.1, q_star_kvar: 188.8}\n"
                            "  - {id: 3, p_star_kw: 389.0, q_star_kvar: 492.1}\n"
                            "  - {id: 4, p_star_kw: 517.4, q_star_kvar: 314.3}\n"
                            "  - {id: 5, p_star_kw: 344.7, q_star_kvar: 188.5}\n"
                            "  - {id: 6, p_star_kw: 783.6, q_star_kvar: -272.5}\n"
                            "  - {id: 7, p_star_kw: 308.3, q_star_kvar: 166.0}\n"
                            "agents: {paper: {dapi: {enabled: false}, phase_consensus: {d_gain_per_s: 0},\n"
                            "  sync_check: {max_phase_sum_deg: 360, max_frequency_error_hz: 5,\n"
                            "               max_voltage_error_percent: 50, dwell_s: 2.0},\n"
                            "  tie_matching: {enabled: false}}}\n"
                            "relays: {paper: {tie_voltage_check: {max_difference_percent: 0}}}\n");
}

TEST(ClosingRecordRun, ABreakerClosedOutOfPhaseIsFlaggedWithTheDroopsSlip) {
  const std::string out = fresh_dir("out_of_phase");
  const Finished run = run_nmg({"run", out_of_phase_scenario(), "--out", out, "--in-process", "--quiet"});
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const auto s = read_json(out + "/summary.json");
  ASSERT_EQ(s["closings_total"].get<int>(), 6);
  bool found = false;
  for (const auto& c : s["closings"]) {
    if (c["breaker_id"].get<int>() != 3) continue;
    found = true;
    // IBR 3 carries its load, 689 kW, against P* = 389 kW: omega - omega* = -m 300 kW
    // (eq. 4), 0.0477 Hz below MG2's, which carries its own P*. 5 % covers the meter's
    // filtered P and the few kW of losses that differ from the served load.
    const double droop_slip_hz = 1e-6 * 300e3 / (2.0 * std::numbers::pi);
    EXPECT_NEAR(std::abs(c["slip_hz"].get<double>()), droop_slip_hz, 0.05 * droop_slip_hz);
    for (const char* pole : {"angle_a_deg", "angle_b_deg", "angle_c_deg"}) {
      EXPECT_GT(std::abs(c[pole].get<double>()), 10.0) << pole;  // past IEEE 1547's 10 deg above 1500 kVA
    }
    EXPECT_FALSE(c["ieee1547_ok"].get<bool>());
    bool angle_flag = false;
    for (const auto& f : c["flags"]) angle_flag = angle_flag || f.get<std::string>() == "ieee1547:angle";
    EXPECT_TRUE(angle_flag);
  }
  EXPECT_TRUE(found);
  EXPECT_GE(s["closings_flagged"].get<int>(), 1);
}

}  // namespace
}  // namespace nmg::test
