// `nmg validate --plan` prints the launch plan as a user reads it: one line
// per process with its restart policy and the command line `nmg run` would start.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "nmg_process.h"

namespace nmg::test {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

TEST(ValidatePlan, PrintsOneCommandLinePerProcess) {
  const Finished f = run_nmg({"validate", "--plan", source_path("configs/standin_7mg.yaml")});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto lines = lines_of(f.stderr_text);  // stdout and stderr share the file
  // The validity line, 1 plant + 7 agents + 6 relays, and what a replacement appends.
  ASSERT_EQ(lines.size(), 1u + 14u + 1u) << f.stderr_text;
  EXPECT_EQ(lines[1].rfind("plant (restart: never): " + std::string(NMG_BIN_DIR) + "/plant --scenario ", 0), 0u)
      << lines[1];
  EXPECT_NE(lines[1].find("--domain <domain>"), std::string::npos) << lines[1];
  EXPECT_EQ(lines[2].rfind("agent1 (restart: on_request): " + std::string(NMG_BIN_DIR) + "/ibr_agent ", 0), 0u)
      << lines[2];
  EXPECT_NE(lines[2].find(" --id 1"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[14].rfind("relay6 (restart: never): " + std::string(NMG_BIN_DIR) + "/breaker_relay ", 0), 0u)
      << lines[14];
  EXPECT_NE(lines[15].find("--restarted --participant-id <participant-id>"), std::string::npos) << lines[15];
}

TEST(ValidatePlan, WithoutTheFlagPrintsOnlyTheValidityLine) {
  const Finished f = run_nmg({"validate", source_path("configs/standin_7mg.yaml")});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  EXPECT_EQ(lines_of(f.stderr_text).size(), 1u) << f.stderr_text;
}

}  // namespace
}  // namespace nmg::test
