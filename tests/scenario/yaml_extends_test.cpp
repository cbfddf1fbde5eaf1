// `extends:`: a variant states only what it changes; maps merge, anything else replaces,
// and a missing base or a cycle is an InputError naming the variant and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/yaml_extends.h"

namespace nmg {
namespace {

const std::string kBase = NMG_SOURCE_DIR "/configs/standin_7mg.yaml";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).lexically_normal().string();
  std::ofstream(path) << text;
  return path;
}

TEST(YamlExtends, AVariantChangesOneNestedFieldAndKeepsEveryOther) {
  const Scenario base = load_scenario(kBase);
  const Scenario v = load_scenario(write_temp("ext_seed.yaml", "extends: " + kBase + "\nseed: 99\ntime: {duration_s: 1.5}\n"));
  EXPECT_EQ(v.seed, 99u);
  EXPECT_EQ(v.time.duration_ns, 1'500'000'000);
  EXPECT_NE(base.time.duration_ns, v.time.duration_ns);
  EXPECT_EQ(v.time.control_period_ns, base.time.control_period_ns);  // a sibling the variant left alone
  EXPECT_EQ(v.ibrs.size(), base.ibrs.size());
  EXPECT_EQ(v.name, base.name);
}

TEST(YamlExtends, ASequenceReplacesTheBasesWholeSequence) {
  const YAML::Node root = YAML::Load(resolved_yaml_text(
      write_temp("ext_seq.yaml", "extends: " + kBase + "\nmicrogrids: [{id: 1, name: only}]\n")));
  ASSERT_TRUE(root["microgrids"].IsSequence());
  EXPECT_EQ(root["microgrids"].size(), 1u);
  EXPECT_FALSE(root["extends"]);
}

TEST(YamlExtends, TheResolvedTextLoadsAsTheSameScenarioWithoutItsBase) {
  const std::string variant = write_temp("ext_res.yaml", "extends: " + kBase + "\nseed: 7\n");
  const Scenario direct = load_scenario(variant);
  const Scenario resolved = load_scenario(write_temp("ext_res_out.yaml", resolved_yaml_text(variant)));
  EXPECT_EQ(resolved.seed, 7u);
  EXPECT_EQ(resolved.ibrs.size(), direct.ibrs.size());
  EXPECT_EQ(resolved.time.duration_ns, direct.time.duration_ns);
  EXPECT_EQ(resolved.communication.t_com_ns, direct.communication.t_com_ns);
}

// Loading `path` fails at the `extends` field of `culprit` (the file whose base is wrong).
void expect_extends_error(const std::string& path, const std::string& problem, const std::string& culprit = "") {
  try {
    load_scenario(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), culprit.empty() ? path : culprit);
    EXPECT_EQ(e.field(), "extends");
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
}

TEST(YamlExtends, AMissingBaseOrACycleIsAnErrorNamingTheField) {
  expect_extends_error(write_temp("ext_missing.yaml", "extends: no_such_base.yaml\n"), "does not exist");
  const std::string b = write_temp("ext_cycle_b.yaml", "extends: ext_cycle_a.yaml\n");
  expect_extends_error(write_temp("ext_cycle_a.yaml", "extends: ext_cycle_b.yaml\n"), "cycle", b);
  expect_extends_error(write_temp("ext_list.yaml", "extends: [a, b]\n"), "path of a base");
}

TEST(YamlExtends, ABaseThatIsAFolderIsAnError) {
  expect_extends_error(write_temp("ext_folder.yaml", "extends: " + ::testing::TempDir() + "\n"), "is not a file");
}

// The field at `line`, wherever it came from, must be named with that line.
void expect_error_at_line(const std::string& path, const std::string& field, int line) {
  try {
    load_scenario(path);
    FAIL() << "no error for " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), field + " (line " + std::to_string(line) + ")") << e.what();
  }
}

TEST(YamlExtends, AnErrorNamesTheLineInTheFileThatHoldsTheField) {
  // Line 3 of the variant: a changed value, a new field, and a list that replaces the base's.
  expect_error_at_line(write_temp("ext_line_value.yaml", "extends: " + kBase + "\ntime:\n  emt_step_us: 7\n"),
                       "time.emt_step_us", 3);
  expect_error_at_line(write_temp("ext_line_key.yaml", "extends: " + kBase + "\ntime:\n  duration_sec: 7\n"),
                       "time.duration_sec", 3);
  expect_error_at_line(write_temp("ext_line_list.yaml", "extends: " + kBase + "\n\nmicrogrids: {id: 1}\n"),
                       "microgrids", 3);
  // Line 2 of a base, loaded through a variant that leaves the field alone.
  const std::string base = write_temp("ext_line_base.yaml", "name: b\nseed: many\nmicrogrids: []\nibrs: []\n");
  expect_error_at_line(write_temp("ext_line_variant.yaml", "extends: " + base + "\nname: v\n"), "seed", 2);
}

TEST(YamlExtends, AFieldNameThatIsNotAPlainWordIsAnInputError) {
  const std::string variant = write_temp("ext_key.yaml", "extends: " + kBase + "\ntime: {[a, b]: 1}\n");
  try {
    load_scenario(variant);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), variant);
    EXPECT_EQ(e.field(), "line 2");
    EXPECT_NE(e.problem().find("plain word"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nmg
