// The second NMG end to end over Fast DDS: IEEE 34 as four microgrids (configs/ieee34_nmg4_averaged.yaml,
// docs/ieee34_nmg.md), the plant, four paper agents and three paper relays as 8 processes, on
// a horizon shortened to 5 s (every breaker closes at 3.26 s; the 10 s run is in the docs).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "nmg/results/csv_table.h"
#include "nmg_process.h"

namespace nmg::test {
namespace {

results::Table table(const std::string& csv) {
  std::ifstream in(csv);
  return results::parse_csv_table(in, csv);
}

// Column `name` of the table's last row.
double last(const results::Table& t, const std::string& name) { return t.at(t.row_count() - 1, t.column(name).value()); }

TEST(Ieee34Run, EightProcessesEqualTheInProcessRunAndCloseEveryBreakerWithinIeee1547) {
  const std::string scenario =
      scenario_extending(source_path("configs/ieee34_nmg4_averaged.yaml"), "ieee34_short.yaml", "time: {duration_s: 5.0}");
  const std::string dds = fresh_dir("ieee34_dds"), ref = fresh_dir("ieee34_ref");
  const Finished run = run_nmg({"run", scenario, "--out", dds, "--quiet"}, std::chrono::seconds(200));
  ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string f : {"plant", "agent1", "agent2", "agent3", "agent4", "relay1", "relay2", "relay3"})
    EXPECT_EQ(first_difference(dds + "/" + f + ".csv", ref + "/" + f + ".csv"), "") << f << ".csv";

  const nlohmann::json s = read_json(dds + "/summary.json");
  EXPECT_TRUE(s["completed"].get<bool>());
  EXPECT_TRUE(s["processes_lost"].empty());
  ASSERT_EQ(s["closings_total"].get<int>(), 3);
  EXPECT_EQ(s["breaker_close_time_s"].size(), 3u);
  for (const auto& c : s["closings"]) EXPECT_TRUE(c["ieee1547_ok"].get<bool>()) << "breaker " << c["breaker_id"];
  EXPECT_EQ(s["closings_failed_ieee1547"].get<int>(), 0);

  // Before the first closing each inverter carries its own island: P = P*, the served load of
  // the phasor power flow of the same circuit at V* (a second method, `nmg served-load`). Tie
  // voltage matching moves the PCCs off V* before the closings, so this is checked on a third,
  // in-process run without it, stopped at 3 s, before its first closing.
  const std::string untrimmed = scenario_extending(scenario, "ieee34_untrimmed.yaml",
                                                   "time: {duration_s: 3.0}\nagents: {paper: {tie_matching: {enabled: false}}}");
  const std::string islands = fresh_dir("ieee34_islands");
  ASSERT_EQ(run_nmg({"run", untrimmed, "--out", islands, "--in-process", "--quiet", "--no-plots"}).exit_code, 0);
  EXPECT_EQ(read_json(islands + "/summary.json")["closings_total"].get<int>(), 0);
  const results::Table islanded = table(islands + "/plant.csv");
  double served_w = 0.0;
  for (int i = 1; i <= 4; ++i) {
    const std::string p = "ibr" + std::to_string(i) + "_";
    const double p_star_w = last(table(islands + "/agent" + std::to_string(i) + ".csv"), "p_star_w");
    served_w += p_star_w;
    EXPECT_NEAR(last(islanded, p + "p_w") / p_star_w, 1.0, 0.015) << "IBR" << i;
    EXPECT_NEAR(last(islanded, p + "f_hz"), 60.0, 0.01) << "IBR" << i;
  }
  // Joined, four equal ratings share the load equally (DAPI, paper eq. 6-7), and the total is
  // still the four islands' load, within the voltage and loss differences of the joined circuit.
  const results::Table joined = table(dds + "/plant.csv");
  double total_w = 0.0;
  for (int i = 1; i <= 4; ++i) total_w += last(joined, "ibr" + std::to_string(i) + "_p_w");
  EXPECT_NEAR(total_w / served_w, 1.0, 0.05);
  for (int i = 1; i <= 4; ++i)
    EXPECT_NEAR(last(joined, "ibr" + std::to_string(i) + "_p_w") / (total_w / 4.0), 1.0, 0.10) << "IBR" << i;
}

}  // namespace
}  // namespace nmg::test
