// How a run ended, from its exit status, summary.json and output.
#include <gtest/gtest.h>

#include "nmg/sweep/run_status.h"

namespace nmg::sweep {
namespace {

TEST(ExitStatus, RoundTripsAndRefusesOtherText) {
  const auto e = parse_exit_status(exit_status_text({124, 12.5}));
  ASSERT_TRUE(e);
  EXPECT_EQ(e->code, 124);
  EXPECT_DOUBLE_EQ(e->wall_time_s, 12.5);
  EXPECT_FALSE(parse_exit_status(""));
  EXPECT_FALSE(parse_exit_status("0"));
  EXPECT_FALSE(parse_exit_status("0 1.0 extra"));
}

TEST(RunVerdict, OkNeedsACompletedSummary) {
  const nlohmann::json done = {{"completed", true}};
  EXPECT_EQ(run_verdict({0, 1}, done, "", 60).status, RunStatus::Ok);
  EXPECT_EQ(run_verdict({0, 1}, std::nullopt, "", 60).status, RunStatus::Failed);
  EXPECT_EQ(run_verdict({0, 1}, nlohmann::json{{"completed", false}}, "", 60).status, RunStatus::Failed);
}

TEST(RunVerdict, SaysWhyARunFailed) {
  const RunVerdict bad = run_verdict(
      {2, 0.1}, std::nullopt,
      "nmg: bad input: runs/p001-s1/run.yaml: time.control_period_ms (line 4): must be at least 0.001\n", 60);
  EXPECT_EQ(bad.status, RunStatus::Failed);
  EXPECT_EQ(bad.reason, "bad input: runs/p001-s1/run.yaml: time.control_period_ms (line 4): must be at least 0.001");
  const RunVerdict incomplete =
      run_verdict({1, 3}, nlohmann::json{{"completed", false}, {"incomplete_reason", "wall-clock timeout"}}, "", 60);
  EXPECT_EQ(incomplete.reason, "incomplete: wall-clock timeout");
  EXPECT_EQ(run_verdict({1, 3}, std::nullopt, "x\nnmg: error: disk full\n\n", 60).reason, "error: disk full");
  const RunVerdict killed = run_verdict({137, 3}, std::nullopt, "", 60);
  EXPECT_NE(killed.reason.find("signal 9"), std::string::npos) << killed.reason;
  const RunVerdict timeout = run_verdict({kTimedOutCode, 60}, std::nullopt, "", 60);
  EXPECT_EQ(timeout.status, RunStatus::Timeout);
  EXPECT_NE(timeout.reason.find("60 s"), std::string::npos) << timeout.reason;
}

}  // namespace
}  // namespace nmg::sweep
