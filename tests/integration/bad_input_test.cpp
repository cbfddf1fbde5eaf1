// Bad input gives exit code 2 and a message that names the file, the field
// and the problem, with nothing started.
#include <gtest/gtest.h>

#include <filesystem>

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
