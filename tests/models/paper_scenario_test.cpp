// The shipped paper scenario: its islanded setpoints are the microgrids' loads in the
// feeder file (paper Sec. IV: "the respective islanded MG served load"), and a bad model
// section is an InputError naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "nmg/core/input_error.h"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/model_checks.h"
#include "nmg/models/paper_params.h"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::models {
namespace {

const std::string kScenario = std::string(NMG_SOURCE_DIR) + "/configs/ieee123_nmg7.yaml";

TEST(PaperScenario, IslandedSetpointsAreEachMicrogridsNominalLoadInTheFeeder) {
  const Scenario s = load_scenario(kScenario);
  const emt_plant::EmtPlantConfig plant = emt_plant_config(s);
  const network::Network feeder = network::read_opendss(plant.feeder_master_file);
  const feeder::NmgLayout layout = feeder::default_nmg_layout();
  std::map<std::string, double> p_w, q_var;
  for (const network::Load& load : feeder.loads) {
    const feeder::Microgrid* mg = layout.microgrid_of_bus(load.bus);
    ASSERT_NE(mg, nullptr) << load.name << " at " << load.bus << " is in no microgrid";
    p_w[mg->name] += load.p_w;
    q_var[mg->name] += load.q_var;
  }
  for (const IbrConfig& ibr : s.ibrs) {
    const control::IbrControllerParams params = paper_controller_params(s, ibr.id);
    const std::string mg = "mg" + std::to_string(ibr.mg);
    EXPECT_NEAR(params.islanded.p_star_w, p_w.at(mg), 1.0) << mg;
    EXPECT_NEAR(params.islanded.q_star_var, q_var.at(mg), 1.0) << mg;
  }
}

TEST(PaperScenario, PassesTheModelChecksWithTheBriefsBreakersInOrder) {
  const Scenario s = load_scenario(kScenario);
  EXPECT_NO_THROW(check_models(s));
  EXPECT_EQ(emt_plant_config(s).breaker_ids, emt_plant::brief_breaker_order());
}

// A copy of the shipped scenario with one text replaced, next to it (relative paths hold).
std::string variant(const std::string& from, const std::string& to) {
  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const std::string path = std::string(NMG_SOURCE_DIR) + "/configs/.test_variant_" +
                           std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".yaml";
  std::ofstream(path) << text;
  return path;
}

void expect_input_error(const std::string& path, const std::string& field, const std::string& problem) {
  try {
    check_models(load_scenario(path));
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(PaperScenario, BadModelSectionsNameTheFieldAndTheProblem) {
  expect_input_error(variant("bridge: switching", "bridge: swiching"), "plant.emt.bridge", "averaged or switching");
  expect_input_error(variant("ieee123/IEEE123Master.dss", "ieee123/missing.dss"), "plant.emt.feeder", "does not exist");
  expect_input_error(variant("{id: 1, mg: 1, bus: \"8\",   rating_kva: 1000, p_star_kw: 400, q_star_kvar: 200}",
                             "{id: 1, mg: 1, bus: \"8\",   rating_kva: 1000}"),
                     "ibrs[0]", "p_star_kw");
  expect_input_error(variant("kappa_s: 0.1", "kapa_s: 0.1"), "agents.paper.dapi.kapa_s", "unknown field");
  expect_input_error(variant("name: \"72-76\"", "name: \"72-77\""), "breakers[4].name", "not a breaker");
  expect_input_error(variant("bus: \"105\"", "bus: \"nowhere\""), "plant.emt", "nowhere");
}

}  // namespace
}  // namespace nmg::models
