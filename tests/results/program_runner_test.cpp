#include <filesystem>

#include <gtest/gtest.h>

#include "nmg/results/program_runner.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

TEST(ProgramRunner, PassesArgumentsWithoutAShell) {
  // A shell would expand these; exec passes them as they are.
  const ProgramResult r = run_program({"/bin/echo", "$(touch /tmp/x) `id` ; *"}, "/");
  ASSERT_TRUE(r.ok()) << r.output;
  EXPECT_EQ(r.output, "$(touch /tmp/x) `id` ; *\n");
}

TEST(ProgramRunner, RunsInTheWorkFolderAndReportsTheExitCode) {
  const testing::TempDir tmp("runner");
  const std::string& dir = tmp.path();
  const ProgramResult pwd = run_program({"/bin/pwd"}, dir);
  EXPECT_EQ(pwd.output, std::filesystem::canonical(dir).string() + "\n");
  const ProgramResult failing = run_program({"/bin/false"}, dir);
  EXPECT_TRUE(failing.started);
  EXPECT_EQ(failing.exit_code, 1);
  EXPECT_FALSE(failing.ok());
}

TEST(ProgramRunner, AMissingProgramIsAMessageNotACrash) {
  const ProgramResult r = run_program({"/nonexistent/gnuplot", "fig6.gp"}, "/");
  EXPECT_FALSE(r.started);
  EXPECT_NE(r.output.find("/nonexistent/gnuplot: not found"), std::string::npos);
}

}  // namespace
}  // namespace nmg::results
