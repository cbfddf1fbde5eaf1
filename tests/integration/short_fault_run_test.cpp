// Issue 13's reduced CI case: the paper's case with averaged inverters, all six breakers
// closed, then a single line-to-ground short at bus 60 (MG4, at breaker 60-160) from 8.0 to
// 8.1 s, as 15 processes over Fast DDS. Protection must isolate the faulted microgrid, the
// others ride through, and the scheme must reclose only through a fresh sync.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "nmg_process.h"

using namespace std::chrono_literals;

namespace nmg::test {
namespace {

std::string fault_scenario(const std::string& name) {
  return scenario_extending(source_path("configs/ieee123_nmg7_fault_averaged.yaml"), name + ".yaml",
                            "plant: {emt: {feeder: " + source_path("configs/ieee123/IEEE123Master.dss") + "}}");
}

// The number after `label` in an event detail ("IBR peak 1.27 pu").
double number_after(const std::string& detail, const std::string& label) {
  const std::size_t at = detail.find(label);
  if (at == std::string::npos) return std::nan("");
  return std::stod(detail.substr(at + label.size()));
}

TEST(ShortFaultRun, ProtectionIsolatesTheFaultedMicrogridAndTheSchemeReclosesAfterFreshSync) {
  const std::string out = fresh_dir("short_fault");
  const Finished run = run_nmg({"run", fault_scenario("short_fault"), "--out", out, "--quiet"}, std::chrono::seconds(200));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  const std::vector<EventRow> ev = event_rows(out);
  const double applied = first_event(ev, "plant", "short_applied", "short 1 at bus 60", 0.0);
  EXPECT_NEAR(applied, 8.0, 0.0111);
  // Bus 60 is MG4's end of 60-160 (breaker 4); MG4's other tie is 13-152 (breaker 2). Both
  // relays see the other microgrids' fault contribution and trip within the 100 ms fault.
  for (const std::string b : {"breaker 2", "breaker 4"}) {
    const double tripped = first_event(ev, "plant", "breaker_tripped", b + ": protection", 0.0);
    EXPECT_GT(tripped, 8.0) << b;
    EXPECT_LT(tripped, 8.1) << b;
  }
  // No other tie opens: MG1-MG2-MG3 and MG5-MG6-MG7 stay joined through the fault.
  for (const std::string b : {"breaker 1", "breaker 3", "breaker 5", "breaker 6"}) {
    EXPECT_TRUE(std::isinf(first_event(ev, "plant", "breaker_tripped", b, 0.0))) << b;
    EXPECT_TRUE(std::isinf(first_event(ev, "plant", "breaker_opened", b, 0.0))) << b;
  }
  // The inverters' current limit (1.2 pu of the reference) holds through the fault, to
  // the current loop's overshoot.
  for (const EventRow& e : ev) {
    if (e.kind != "short_cleared") continue;
    EXPECT_LT(number_after(e.detail, "IBR peak "), 1.35) << e.detail;
  }
  // Reclosing: MG4's sync (restarted by the trips) must rise anew after the fault is
  // cleared, and each breaker closes only after it.
  const double mg4_synced = first_event(ev, "agent4", "sync_rose", "", 8.1);
  ASSERT_LT(mg4_synced, 20.0) << "agent 4 never synchronized again";
  for (const std::string b : {"breaker 2", "breaker 4"}) {
    const double reclosed = first_event(ev, "plant", "breaker_closed", b, 8.1);
    ASSERT_LT(reclosed, 20.0) << b << " never closed again";
    EXPECT_GT(reclosed, mg4_synced) << b;
  }
  // The loops recover without windup and the angle reference does not run away: within
  // 0.2 s of clearing every PCC is back within 5 % of V* and 0.05 Hz of 60 Hz, and no PCC
  // angle leaves +-10 deg (measured: 59 ms, 25 ms, 2.0 deg).
  const auto rows = csv_rows(out + "/plant.csv");
  std::vector<std::string> header;
  {
    std::stringstream line(rows.front());
    for (std::string cell; std::getline(line, cell, ',');) header.push_back(cell);
  }
  const auto column = [&](const std::string& name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const double v_star = 480.0 * std::sqrt(2.0) / std::sqrt(3.0);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::vector<double> f;
    std::stringstream line(rows[r]);
    for (std::string cell; std::getline(line, cell, ',');) f.push_back(std::stod(cell));
    const double t = f[column("time_s")];
    if (t < 8.3) continue;
    for (int i = 1; i <= 7; ++i) {
      const std::string p = "ibr" + std::to_string(i) + "_";
      EXPECT_NEAR(f[column(p + "v_peak_v")] / v_star, 1.0, 0.05) << p << " at " << t;
      EXPECT_NEAR(f[column(p + "f_hz")], 60.0, 0.05) << p << " at " << t;
      EXPECT_LT(std::abs(f[column(p + "theta_rad")]), 10.0 * 3.14159265358979 / 180.0) << p << " at " << t;
    }
    if (HasFailure()) break;  // one row's report is enough
  }
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["stable"].get<bool>());
  EXPECT_LE(summary["freq_dev_hz_final"].get<double>(), 0.01);
}

// `nmg fault DIR short` against a running run (docs/faults.md, "On demand"), in-process (the
// same plant core and request files as over DDS, at a seventh of the cost): no scheduled
// short, bus 60 declared as a fault point, the same SLG sent once every breaker is closed.
// Protection must isolate MG4 as in the scheduled case; a bus not declared is bad input.
TEST(ShortFaultRun, AnOnDemandShortAtADeclaredFaultPointTripsTheFaultedMicrogridsTies) {
  const std::string out = fresh_dir("short_on_demand");
  const std::string scenario = scenario_extending(
      source_path("configs/ieee123_nmg7_fault_averaged.yaml"), "short_on_demand.yaml",
      "plant: {emt: {feeder: " + source_path("configs/ieee123/IEEE123Master.dss") +
          "}}\ntime: {duration_s: 10.0}\nfaults: []\nfault_points: [\"60\", \"13\"]");
  NmgProcess nmg({"run", scenario, "--in-process", "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 631, 200s));  // 7.0 s: every breaker closed by 6.40 s (docs/results.md)
  const Finished undeclared = run_nmg({"fault", out, "short", "--bus", "67", "--phases", "ag"});
  EXPECT_EQ(undeclared.exit_code, 2);
  EXPECT_NE(undeclared.stderr_text.find("'67' is not a fault point"), std::string::npos) << undeclared.stderr_text;
  EXPECT_NE(undeclared.stderr_text.find("fault_points"), std::string::npos) << undeclared.stderr_text;
  const Finished sent = run_nmg({"fault", out, "short", "--bus", "60", "--phases", "ag", "--r-ohm", "0.01",
                                 "--r-ground-ohm", "0.1", "--duration-s", "0.1"});
  ASSERT_EQ(sent.exit_code, 0) << sent.stderr_text;
  const Finished f = nmg.wait(300s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const std::vector<EventRow> ev = event_rows(out);
  const std::string label = "short 1 (on demand; not reproducible) at bus 60 phases ag";
  const double applied = first_event(ev, "plant", "short_applied", label, 0.0);
  ASSERT_GE(applied, 7.0);
  ASSERT_LT(applied, 9.7) << "the request came too late to see the trips";
  const double cleared = first_event(ev, "plant", "short_cleared", label, applied);
  EXPECT_NEAR(cleared, applied + 0.1, 0.0112);  // at the tick whose period holds the clearing
  for (const std::string b : {"breaker 2", "breaker 4"}) {
    const double tripped = first_event(ev, "plant", "breaker_tripped", b + ": protection", applied);
    EXPECT_GT(tripped, applied) << b;
    EXPECT_LT(tripped, applied + 0.1) << b;
  }
  for (const std::string b : {"breaker 1", "breaker 3", "breaker 5", "breaker 6"})
    EXPECT_TRUE(std::isinf(first_event(ev, "plant", "breaker_tripped", b, 0.0))) << b;
  // Measured at the clearing, as a scheduled short: MG4's inverter alone feeds it by then.
  for (const EventRow& e : ev) {
    if (e.kind == "short_cleared") {
      EXPECT_LT(number_after(e.detail, "IBR peak "), 1.35) << e.detail;
    }
  }
  EXPECT_TRUE(std::filesystem::is_empty(out + "/short_requests"));  // taken
  // In one process too, a short on demand acts at a wall-clock tick.
  const auto summary = read_json(out + "/summary.json");
  EXPECT_FALSE(summary["reproducible"].get<bool>());
  EXPECT_EQ(summary["unreproducible_cause"], "on-demand short");
}

}  // namespace
}  // namespace nmg::test
