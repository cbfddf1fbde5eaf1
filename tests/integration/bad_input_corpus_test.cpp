// The bad-input corpus (tests/bad_inputs/cases.yaml): every broken scenario or feeder there is
// exit code 2 from `nmg validate` and from `nmg run`, whose message names the file, the field
// (or the feeder's file and line) and the problem, and a run that starts nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "nmg_process.h"

namespace nmg::test {
namespace {

namespace fs = std::filesystem;

struct BadInput {
  std::string name;                 // the test's name
  std::string path;                 // absolute
  bool absent = false;              // the case is a file that does not exist
  std::vector<std::string> expect;  // texts stderr must hold besides the path
};

// gtest names a failing case by this, not by its bytes.
void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

std::string corpus_path(const std::string& relative) {
  return fs::path(source_path("tests/bad_inputs/" + relative)).lexically_normal().string();
}

YAML::Node manifest() { return YAML::LoadFile(corpus_path("cases.yaml")); }

std::vector<BadInput> bad_inputs() {
  std::vector<BadInput> out;
  for (const YAML::Node& c : manifest()["cases"]) {
    out.push_back({c["name"].as<std::string>(), corpus_path(c["file"].as<std::string>()),
                   c["absent"].as<bool>(false), c["expect"].as<std::vector<std::string>>()});
  }
  return out;
}

class BadInputCorpus : public ::testing::TestWithParam<BadInput> {
 protected:
  // The case is what it claims: a file that is there (a mistyped name would pass as a
  // missing file), or, for a missing-file case, one that is not.
  void SetUp() override { ASSERT_EQ(fs::exists(GetParam().path), !GetParam().absent) << GetParam().path; }

  static void expect_bad_input(const Finished& f) {
    const BadInput& c = GetParam();
    EXPECT_EQ(f.exit_code, 2) << f.stderr_text;
    EXPECT_NE(f.stderr_text.find(c.path), std::string::npos) << "the file is not named:\n" << f.stderr_text;
    for (const std::string& text : c.expect) {
      EXPECT_NE(f.stderr_text.find(text), std::string::npos) << "'" << text << "' is not said:\n" << f.stderr_text;
    }
  }
};

TEST_P(BadInputCorpus, ValidateExitsWith2NamingFileFieldAndProblem) {
  expect_bad_input(run_nmg({"validate", GetParam().path}, std::chrono::seconds(60)));
}

TEST_P(BadInputCorpus, RunExitsWith2AndStartsNothing) {
  const std::string out = fresh_dir("bad_input_" + GetParam().name);
  expect_bad_input(run_nmg({"run", GetParam().path, "--out", out}, std::chrono::seconds(60)));
  EXPECT_FALSE(fs::exists(out + "/processes.json")) << "processes were started";
}

INSTANTIATE_TEST_SUITE_P(Cases, BadInputCorpus, ::testing::ValuesIn(bad_inputs()),
                         [](const ::testing::TestParamInfo<BadInput>& param_info) { return param_info.param.name; });

// Each case differs from a valid base in one change only, so the base must pass.
TEST(BadInputCorpusBases, TheBasesOfTheCasesAreValid) {
  for (const YAML::Node& base : manifest()["valid"]) {
    const Finished f = run_nmg({"validate", corpus_path(base.as<std::string>())}, std::chrono::seconds(60));
    EXPECT_EQ(f.exit_code, 0) << base.as<std::string>() << ":\n" << f.stderr_text;
  }
}

}  // namespace
}  // namespace nmg::test
