// A run's scenario: the base with the run's values and seed, read back by
// the scenario loader itself (the independent check that they landed).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/sweep/run_scenario.h"
#include "sweep_test_files.h"

namespace nmg::sweep {
namespace {

using test::TempFolder;

TEST(PathSteps, SplitsKeysAndListIndices) {
  EXPECT_EQ(path_steps("ibrs[2].p_star_kw"), (std::vector<std::string>{"ibrs", "[2]", "p_star_kw"}));
  EXPECT_EQ(path_steps("time.mode"), (std::vector<std::string>{"time", "mode"}));
  EXPECT_THROW(path_steps("time..mode"), std::invalid_argument);
  EXPECT_THROW(path_steps(".mode"), std::invalid_argument);
  EXPECT_THROW(path_steps("ibrs[x].bus"), std::invalid_argument);
  EXPECT_THROW(path_steps("ibrs[1"), std::invalid_argument);
}

TEST(RunScenario, TheLoaderReadsTheRunsValuesAndSeed) {
  TempFolder dir;
  const std::string base = test::source_path("configs/standin_7mg.yaml");
  const FieldValues values{{"communication.t_com_ms", "500"},
                           {"communication.agent_link.loss", "0.2"},
                           {"time.realtime_scale", "2"},  // declared, not in the base: created
                           {"microgrids[1].name", "second"}};
  const std::string file = dir.write("run.yaml", run_scenario_yaml(base, values, 5, "run p001-s5\nof a test"));
  const Scenario s = load_scenario(file);
  EXPECT_EQ(s.communication.t_com_ns, 500'000'000);
  EXPECT_DOUBLE_EQ(s.communication.default_agent_link.loss_probability, 0.2);
  EXPECT_DOUBLE_EQ(s.time.realtime_scale, 2.0);
  EXPECT_EQ(s.microgrids.at(1).name, "second");
  EXPECT_EQ(s.seed, 5u);
  // The rest is the base's.
  const Scenario b = load_scenario(base);
  EXPECT_EQ(s.time.control_period_ns, b.time.control_period_ns);
  EXPECT_EQ(s.breakers.size(), b.breakers.size());
  EXPECT_EQ(test::read_text(file).rfind("# run p001-s5\n# of a test\n", 0), 0u);
}

TEST(RunScenario, LeavesTheDomainToTheLauncher) {
  TempFolder dir;
  const std::string base =
      dir.write("base.yaml", "extends: " + test::source_path("configs/standin_7mg.yaml") + "\ndds: {domain_id: 7}\n");
  ASSERT_EQ(load_scenario(base).dds.domain_id, 7);  // the negative control: the base does fix it
  const Scenario s = load_scenario(dir.write("run.yaml", run_scenario_yaml(base, {}, 1, "")));
  EXPECT_FALSE(s.dds.domain_id.has_value());
}

TEST(RunScenario, MakesTheFeederPathAbsoluteForARunFolderElsewhere) {
  const std::string base = test::source_path("configs/ieee123_nmg7_averaged.yaml");
  const std::string text = run_scenario_yaml(base, {}, 1, "");
  // The loader takes a relative feeder from the scenario file's folder (the base's): the same file, absolute.
  const std::string feeder =
      std::filesystem::path(test::source_path("configs/ieee123/IEEE123Master.dss")).lexically_normal().string();
  ASSERT_TRUE(std::filesystem::exists(feeder));
  EXPECT_NE(text.find("feeder: " + feeder + "\n"), std::string::npos) << text;
  EXPECT_EQ(text.find("feeder: ieee123/"), std::string::npos);
}

TEST(RunScenario, RefusesAListItemTheBaseDoesNotHave) {
  const std::string base = test::source_path("configs/standin_7mg.yaml");
  EXPECT_THROW(run_scenario_yaml(base, {{"ibrs[9].mg", "1"}}, 1, ""), InputError);
}

}  // namespace
}  // namespace nmg::sweep
