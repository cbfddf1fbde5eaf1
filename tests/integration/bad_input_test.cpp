// Bad input gives exit code 2 and a message that names the file, the field
// and the problem, with nothing started.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "nmg_process.h"

namespace nmg::test {
namespace {

TEST(BadInput, ValidateRejectsAnEmtStepThatDoesNotDivideTheControlPeriod) {
  const std::string bad =
      scenario_variant(source_path("configs/standin_7mg.yaml"), "bad_step.yaml", "emt_step_us: 20", "emt_step_us: 7");
  const Finished f = run_nmg({"validate", bad});
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.stderr_text.find(bad), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("time.emt_step_us"), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("divide"), std::string::npos) << f.stderr_text;
}

TEST(BadInput, RunWithAMissingScenarioStartsNothingAndExitsWith2) {
  const std::string out = fresh_dir("missing_scenario");
  const Finished f = run_nmg({"run", "/nonexistent.yaml", "--out", out});
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.stderr_text.find("/nonexistent.yaml"), std::string::npos) << f.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(out + "/processes.json"));
}

TEST(BadInput, UnknownSubcommandOrOptionExitsWith2) {
  EXPECT_EQ(run_nmg({"frobnicate"}).exit_code, 2);
  EXPECT_EQ(run_nmg({"run", "--no-such-option"}).exit_code, 2);
}

TEST(BadInput, ValidAcceptsTheShippedScenario) {
  const Finished f = run_nmg({"validate", source_path("configs/standin_7mg.yaml")});
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
}

}  // namespace
}  // namespace nmg::test

namespace nmg::test {
namespace {

// `nmg powerflow` as a user runs it reproduces the published IEEE 123 node
// voltages (issue 3 acceptance: 0.002 pu and 0.2 degrees on every node-phase).
TEST(PowerflowCommand, WritesVoltagesThatMatchThePublishedIeee123Table) {
  const std::string out = fresh_dir("powerflow") + "/v.csv";
  const Finished f = run_nmg({"powerflow", source_path("configs/ieee123/IEEE123Master_IEEElengths.dss"), "--taps",
                              "creg1a=7 creg2a=-1 creg3a=0 creg3c=-1 creg4a=8 creg4b=1 creg4c=5", "--out", out});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  std::map<std::pair<std::string, int>, std::pair<double, double>> ours;
  for (const auto& row : csv_rows(out)) {
    char bus[64];
    int phase = 0;
    double v = 0, a = 0;
    if (std::sscanf(row.c_str(), "%63[^,],%d,%lf,%lf", bus, &phase, &v, &a) == 4) ours[{bus, phase}] = {v, a};
  }
  int compared = 0;
  for (const auto& row : csv_rows(source_path("tests/data/ieee123_published_voltages.csv"))) {
    char name[64], bus[64];
    int phase = 0;
    double v = 0, a = 0;
    if (row.empty() || row[0] == '#' ||
        std::sscanf(row.c_str(), "%63[^,],%63[^,],%d,%lf,%lf", name, bus, &phase, &v, &a) != 5) {
      continue;
    }
    const auto it = ours.find({bus, phase});
    ASSERT_NE(it, ours.end()) << bus << "." << phase;
    EXPECT_NEAR(it->second.first, v, 0.002) << bus << "." << phase;
    EXPECT_NEAR(std::remainder(it->second.second - a, 360.0), 0.0, 0.2) << bus << "." << phase;
    ++compared;
  }
  EXPECT_GE(compared, 260);
}

// The islanded NMG export: the six inter-MG breakers of the brief plus the
// feeder's own switches are switches, and there is a 480 V slot per MG.
TEST(ExportNetworkCommand, WritesTheIslandedNmgWithItsBreakersAndSlots) {
  const std::string out = fresh_dir("export") + "/nmg.json";
  const Finished f =
      run_nmg({"export-network", source_path("configs/ieee123/IEEE123Master.dss"), "--layout",
               source_path("configs/ieee123/nmg7_layout.yaml"), "--out", out});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto j = read_json(out);
  EXPECT_GE(j["switches"].size(), 8u);     // Sw1..Sw8 of the feeder plus 13-18 and 72-76
  EXPECT_GE(j["transformers"].size(), 7u + 4u);  // one slot per MG plus the regulators
  EXPECT_GT(j["nodes"].size(), 300u);      // every phase node explicit
}

// A layout file alone against its feeder: the shipped one is valid, a broken one is bad input
// listing every problem at its field and line of the layout file.
TEST(ValidateLayoutCommand, ChecksALayoutFileAgainstItsFeeder) {
  const std::string feeder = source_path("configs/ieee123/IEEE123Master.dss");
  const Finished good = run_nmg({"validate", source_path("configs/ieee123/nmg7_layout.yaml"), "--feeder", feeder});
  EXPECT_EQ(good.exit_code, 0) << good.stderr_text;

  const std::string bad = source_path("tests/bad_inputs/layouts/bus_in_two_mgs.yaml");
  const Finished f = run_nmg({"validate", bad, "--feeder", feeder});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(bad), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("microgrids[1].buses[18] (line 8): bus 7: in both microgrid mg1 and microgrid mg2"),
            std::string::npos)
      << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("microgrid mg2: not one island"), std::string::npos) << f.stderr_text;
}

TEST(PowerflowCommand, ATruncatedFeederFileIsBadInputNamingTheFile) {
  const std::string dir = fresh_dir("truncated_feeder");
  std::filesystem::copy(source_path("configs/ieee123"), dir, std::filesystem::copy_options::recursive);
  const std::string broken = dir + "/IEEE123Loads.DSS";
  const std::string text = read_text(broken);
  std::ofstream(broken) << text.substr(0, text.size() / 2) << "\nNew Load.cut Bus1=";
  const Finished f = run_nmg({"powerflow", dir + "/IEEE123Master.dss", "--out", dir + "/v.csv"});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(broken), std::string::npos) << f.stderr_text;
}

const std::string kIeee123 = "configs/ieee123/IEEE123Master_IEEElengths.dss";

// `nmg faultstudy` as a user runs it: every bus, each fault type with its phases.
TEST(FaultstudyCommand, WritesTheFaultsOfEveryBusOfIeee123) {
  const std::string out = fresh_dir("faultstudy") + "/faults.csv";
  const Finished f = run_nmg({"faultstudy", source_path(kIeee123), "--taps", "creg1a=7,creg2a=-1", "--out", out});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const std::vector<std::string> rows = csv_rows(out);
  ASSERT_FALSE(rows.empty());
  EXPECT_EQ(rows.front(), "bus,fault,phases,phase,i_a,angle_deg");
  std::map<std::string, int> per_fault;
  for (const std::string& row : rows)
    if (row.rfind("13,", 0) == 0) ++per_fault[row.substr(3, row.find(',', 3) - 3)];
  EXPECT_EQ(per_fault["3ph"], 4);  // phases 1, 2, 3 and the positive sequence
  EXPECT_EQ(per_fault["ll"], 6);   // three pairs, two phases each
  EXPECT_EQ(per_fault["slg"], 3);
}

TEST(FaultstudyCommand, AnUnknownRegulatorIsBadInputNamingIt) {
  const Finished f = run_nmg({"faultstudy", source_path(kIeee123), "--taps", "creg9z=3", "--out",
                              fresh_dir("faultstudy_taps") + "/f.csv"});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("--taps"), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("creg9z"), std::string::npos) << f.stderr_text;
}

TEST(FaultstudyCommand, AnUnreadableFeederIsBadInputNamingTheFileAndLine) {
  const std::string feeder = source_path("tests/bad_inputs/feeders/undefined_linecode.dss");
  const std::string out = fresh_dir("faultstudy_feeder") + "/f.csv";
  const Finished f = run_nmg({"faultstudy", feeder, "--out", out});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(feeder + ":3"), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("'1x' is not defined"), std::string::npos) << f.stderr_text;
  EXPECT_FALSE(std::filesystem::exists(out));  // nothing half-written
  EXPECT_EQ(run_nmg({"faultstudy", "/nonexistent/feeder.dss", "--out", out}).exit_code, 2);
}

TEST(FaultstudyCommand, AnUnwritableOutputIsBadInputNamingIt) {
  const std::string out = "/nonexistent-folder/faults.csv";
  const Finished f = run_nmg({"faultstudy", source_path(kIeee123), "--out", out});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("--out"), std::string::npos) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find(out), std::string::npos) << f.stderr_text;
}

TEST(FaultstudyCommand, ANegativeFaultResistanceIsBadInput) {
  const Finished f = run_nmg({"faultstudy", source_path(kIeee123), "--r-fault-ohm", "-1", "--out",
                              fresh_dir("faultstudy_rf") + "/f.csv"});
  EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
  EXPECT_NE(f.stderr_text.find("--r-fault-ohm"), std::string::npos) << f.stderr_text;
}

}  // namespace
}  // namespace nmg::test
