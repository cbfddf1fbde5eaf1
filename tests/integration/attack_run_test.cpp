// Staged attacks (docs/attacks.md) in whole runs: a compromised agent's wrong
// consensus samples change the run only from the first one its neighbours
// use, a no-op attack changes nothing (the negative control: the comparison
// sees what it should), and over Fast DDS the attacked run is the in-process
// run byte for byte. On the stand-in case, whose agents use every neighbour's
// Omega at once: seconds, not minutes, on CI's two cores.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nmg_process.h"

namespace nmg::test {
namespace {

const std::vector<std::string> kFiles = {"plant",  "agent1", "agent2", "agent3", "agent4", "agent5", "agent6",
                                         "agent7", "relay1", "relay2", "relay3", "relay4", "relay5", "relay6"};

std::string standin_with(const std::string& name, const std::string& faults) {
  return scenario_extending(source_path("configs/standin_7mg.yaml"), name + ".yaml",
                            "time: {duration_s: 4.0}\n" + faults);
}

std::string run_in_process(const std::string& name, const std::string& faults) {
  const std::string out = fresh_dir(name);
  const Finished f = run_nmg({"run", standin_with(name, faults), "--out", out, "--in-process", "--quiet"});
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  return out;
}

// The T_com schedule's send tick for 2 s: the first 11.1 ms tick at or after it (180.18 -> 181).
constexpr std::size_t kAttackTick = 181;
// Its row in a time series: the header, then one row per tick from 0.
constexpr std::size_t kLinesThroughAttackTick = 1 + kAttackTick + 1;

TEST(StagedAttacks, AnOffsetChangesTheRunOnlyFromTheTickAfterItsFirstSampleAndANoOpChangesNothing) {
  const std::string plain = run_in_process("attack_plain", "");
  const std::string attacked =
      run_in_process("attack_offset", "faults: [{falsify: agent4, at_s: 2.0, until_s: 3.0, field: omega_secondary, "
                                      "offset: 0.5}]\n");
  // Negative control: scale 1 sends every sample as it was, through the same code path.
  const std::string no_op = run_in_process(
      "attack_no_op", "faults: [{falsify: agent4, at_s: 2.0, until_s: 3.0, field: omega_secondary, scale: 1}]\n");
  for (const std::string& f : kFiles) {
    const std::string a = plain + "/" + f + ".csv";
    // Before the falsified sample is sent, and at its own tick, nothing differs anywhere.
    EXPECT_EQ(first_difference(a, attacked + "/" + f + ".csv", kLinesThroughAttackTick), "") << f;
    EXPECT_EQ(first_difference(a, no_op + "/" + f + ".csv"), "") << f;
  }
  // Agent 4's communication neighbours (MG1 and MG5 share a breaker with MG4) integrate the
  // sample at the next tick: their Omega differs from that row on.
  for (const std::string f : {"agent1", "agent5"}) {
    const auto a = csv_rows(plain + "/" + f + ".csv"), b = csv_rows(attacked + "/" + f + ".csv");
    ASSERT_GT(a.size(), kLinesThroughAttackTick);
    EXPECT_NE(a[kLinesThroughAttackTick], b[kLinesThroughAttackTick]) << f;
  }
  // A neighbour that is not agent 4's (MG7 is MG5's only) sees it later, through the consensus.
  EXPECT_EQ(first_difference(plain + "/agent7.csv", attacked + "/agent7.csv", kLinesThroughAttackTick + 1), "");
  const auto events = event_rows(attacked);
  EXPECT_NEAR(first_event(events, "agent4", "attack_began", "IBR 4 sends falsify omega_secondary offset 0.5", 0.0),
              kAttackTick * 0.0111, 1e-6);
  EXPECT_NEAR(first_event(events, "agent4", "attack_ended", "", 0.0), 271 * 0.0111, 1e-6);  // 3 s: tick 271
}

TEST(StagedAttacks, OverDdsEveryKindOfAttackReproducesTheInProcessRunExactly) {
  const std::string faults =
      "faults:\n"
      "  - {falsify: agent4, at_s: 1.0, until_s: 2.0, field: omega_secondary, offset: 0.5}\n"
      "  - {falsify: agent4, at_s: 2.0, until_s: 3.0, field: theta, scale: -1}\n"
      "  - {falsify: agent2, at_s: 2.0, until_s: 4.0, replay_from_s: 0.0}\n"
      "  - {falsify: agent6, at_s: 1.5, until_s: 3.5, freeze: true}\n";
  const std::string scenario = standin_with("attack_every", faults);
  const std::string dds = fresh_dir("attack_every_dds"), ref = fresh_dir("attack_every_ref");
  const Finished f = run_nmg({"run", scenario, "--out", dds, "--quiet"});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string& p : kFiles)
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", ref + "/" + p + ".csv"), "") << p;
  const auto events = event_rows(dds);
  for (const std::string agent : {"agent2", "agent4", "agent6"})
    EXPECT_LT(first_event(events, agent, "attack_began", "IBR", 0.0), 4.0) << agent;
  // And the attacks did something: the plain run differs.
  const std::string plain = run_in_process("attack_every_plain", "");
  EXPECT_NE(first_difference(plain + "/agent5.csv", ref + "/agent5.csv"), "");
}

}  // namespace
}  // namespace nmg::test
