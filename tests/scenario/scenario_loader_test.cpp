#include <gtest/gtest.h>

#include <fstream>
#include <regex>

#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg {
namespace {

const std::string kBase = NMG_SOURCE_DIR "/configs/standin_7mg.yaml";

std::string read(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// Replaces the first match of `pattern` in the base scenario.
std::string variant(const std::string& name, const std::string& pattern, const std::string& replacement) {
  const std::string base = read(kBase);
  const std::string out = std::regex_replace(base, std::regex(pattern), replacement,
                                             std::regex_constants::format_first_only);
  EXPECT_NE(out, base) << "pattern not found: " << pattern;
  return write_temp(name, out);
}

// The error must name the file, the field and the problem.
void expect_error(const std::string& path, const std::string& field, const std::string& problem) {
  try {
    load_scenario(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

TEST(ScenarioLoader, ReadsTheShippedStandinScenario) {
  const Scenario s = load_scenario(kBase);
  EXPECT_EQ(s.ibrs.size(), 7u);
  EXPECT_EQ(s.breakers.size(), 6u);
  EXPECT_EQ(s.time.control_period_ns, 11'100'000);
  EXPECT_EQ(s.communication.t_com_ns, 1'000'000'000);
  EXPECT_EQ(s.last_tick(), 540);  // 6 s / 11.1 ms = 540.5, floored
  // MG adjacency along the six breakers: a tree on 7 nodes has 6 edges.
  EXPECT_EQ(s.communication.edges.size(), 6u);
}

TEST(ScenarioLoader, MissingFileIsAnInputError) {
  expect_error("/nonexistent/scenario.yaml", "(file)", "does not exist");
}

TEST(ScenarioLoader, YamlSyntaxErrorNamesTheLine) {
  expect_error(write_temp("syntax.yaml", "name: x\ntime: {mode: [\n"), "line", "YAML syntax");
}

TEST(ScenarioLoader, MissingRequiredFieldIsNamed) {
  expect_error(variant("noname.yaml", "name: [^\n]*\n", ""), "name", "required");
}

TEST(ScenarioLoader, UnknownFieldIsNamedWithTheAllowedOnes) {
  expect_error(variant("extra.yaml", "  duration_s:", "  duration_sec:"), "time.duration_sec", "unknown field");
}

TEST(ScenarioLoader, WrongTypeIsNamed) {
  expect_error(variant("type.yaml", "duration_s: 6.0", "duration_s: six"), "time.duration_s", "must be a number");
}

TEST(ScenarioLoader, EmtStepThatDoesNotDivideTheControlPeriodIsRejected) {
  expect_error(variant("step.yaml", "emt_step_us: 20", "emt_step_us: 7"), "time.emt_step_us", "divide");
}

TEST(ScenarioLoader, DuplicateIbrIdIsRejected) {
  expect_error(variant("dup.yaml", "\\{id: 2, mg: 2\\}", "{id: 1, mg: 2}"), "ibrs[1].id", "duplicate");
}

TEST(ScenarioLoader, UnknownMicrogridIsRejected) {
  expect_error(variant("mg.yaml", "mg_a: 5, mg_b: 7", "mg_a: 5, mg_b: 9"), "breakers[5].mg_b", "unknown microgrid");
}

TEST(ScenarioLoader, DisconnectedCommunicationGraphIsRejected) {
  expect_error(variant("graph.yaml", "graph: mg_adjacency",
                       "graph: explicit\n  edges: [[1, 2], [2, 3], [4, 5], [5, 6], [5, 7]]"),
               "communication", "not connected");
}

TEST(ScenarioLoader, LossOutsideZeroToOneIsRejected) {
  expect_error(variant("loss.yaml", "agent_link: \\{latency_ms: 0, jitter_ms: 0, loss: 0.0\\}",
                       "agent_link: {latency_ms: 0, jitter_ms: 0, loss: 1.5}"),
               "communication.agent_link.loss", "between 0 and 1");
}

TEST(ScenarioLoader, AFieldNameThatIsNotAPlainWordIsAnInputError) {
  expect_error(write_temp("key.yaml", "name: x\n[a, b]: 1\n"), "(top level) (line 2)", "plain word");
}

TEST(ScenarioLoader, MissingFastDdsProfilesAreRejectedBeforeAnyProcessLoadsThem) {
  expect_error(variant("xml.yaml", "\nmicrogrids:", "\ndds: {profiles_xml: /nonexistent/p.xml}\nmicrogrids:"),
               "dds.profiles_xml", "'/nonexistent/p.xml' does not exist");
}

}  // namespace
}  // namespace nmg
