// The shipped paper scenarios: their islanded setpoints are each microgrid's served load
// (paper Sec. IV) from the phasor power flow of the plant's own circuit, that load is the
// feeder file's nominal load corrected by at most 10 %, and a bad model section is an
// InputError naming the file and the field.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "nmg/core/input_error.h"
#include "nmg/emt_plant/served_load.hpp"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/model_checks.h"
#include "nmg/models/paper_params.h"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::models {
namespace {

const std::string kScenario = std::string(NMG_SOURCE_DIR) + "/configs/ieee123_nmg7.yaml";
const std::string kAveraged = std::string(NMG_SOURCE_DIR) + "/configs/ieee123_nmg7_averaged.yaml";

struct MicrogridLoad {
  double p_w = 0.0, q_var = 0.0;
};

// Each microgrid's spot loads at their rated voltage, summed straight from the feeder file.
std::map<std::string, MicrogridLoad> nominal_loads(const emt_plant::EmtPlantConfig& plant) {
  const network::Network feeder = network::read_opendss(plant.feeder_master_file);
  std::map<std::string, MicrogridLoad> sums;
  for (const network::Load& load : feeder.loads) {
    const feeder::Microgrid* mg = plant.layout.microgrid_of_bus(load.bus);
    if (mg == nullptr) throw std::runtime_error(load.name + " at " + load.bus + " is in no microgrid");
    sums[mg->name].p_w += load.p_w;
    sums[mg->name].q_var += load.q_var;
  }
  return sums;
}

class ShippedPaperScenario : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedPaperScenario, IslandedSetpointsAreEachMicrogridsServedLoad) {
  const Scenario s = load_scenario(GetParam());
  const std::vector<emt_plant::ServedLoad> served = emt_plant::islanded_served_load(emt_plant_config(s));
  ASSERT_EQ(served.size(), s.ibrs.size());
  for (const emt_plant::ServedLoad& load : served) {
    const control::IbrControllerParams params = paper_controller_params(s, load.ibr_id);
    // The file holds the values `nmg served-load` prints, rounded to 0.1 kW and 0.1 kvar.
    EXPECT_NEAR(params.islanded.p_star_w, load.p_w, 50.0) << load.microgrid;
    EXPECT_NEAR(params.islanded.q_star_var, load.q_var, 50.0) << load.microgrid;
  }
}

INSTANTIATE_TEST_SUITE_P(BothCases, ShippedPaperScenario, ::testing::Values(kScenario, kAveraged));

TEST(PaperScenario, ServedLoadIsTheFeedersNominalLoadWithinTenPercent) {
  const emt_plant::EmtPlantConfig plant = emt_plant_config(load_scenario(kScenario));
  const std::map<std::string, MicrogridLoad> nominal = nominal_loads(plant);
  for (const emt_plant::ServedLoad& load : emt_plant::islanded_served_load(plant)) {
    // Constant-impedance loads at a PCC held at 1 pu see 0.94-1.01 pu (MG6's capacitors
    // raise it), and the lines add their losses: P within 10 % of the nominal sum.
    EXPECT_NEAR(load.p_w / nominal.at(load.microgrid).p_w, 1.0, 0.10) << load.microgrid;
    EXPECT_GT(load.v_pcc_pu, 0.9) << load.microgrid;
    EXPECT_LT(load.v_pcc_pu, 1.05) << load.microgrid;
  }
}

TEST(PaperScenario, PassesTheModelChecksWithTheBriefsBreakersInOrder) {
  const Scenario s = load_scenario(kScenario);
  EXPECT_NO_THROW(check_models(s));
  EXPECT_EQ(emt_plant_config(s).breaker_ids, emt_plant::brief_breaker_order());
}

// A variant in another folder that extends the shipped scenario finds the feeder the base
// names relative to itself; a feeder the variant names itself is taken from its own folder.
TEST(PaperScenario, ARelativeFeederIsTakenFromTheFolderOfTheFileThatNamesIt) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "relative_feeder";
  std::filesystem::create_directories(dir / "ieee123");
  const std::filesystem::path shipped_feeder = std::filesystem::path(NMG_SOURCE_DIR) / "configs/ieee123/IEEE123Master.dss";
  std::ofstream(dir / "inherits.yaml") << "extends: " << kScenario << "\nseed: 3\n";
  EXPECT_TRUE(std::filesystem::equivalent(emt_plant_config(load_scenario((dir / "inherits.yaml").string())).feeder_master_file,
                                          shipped_feeder));

  // A base named by a path relative to the working folder (as on the command line).
  const std::string averaged_from_here = std::filesystem::relative(kAveraged).string();
  ASSERT_TRUE(std::filesystem::path(averaged_from_here).is_relative());
  EXPECT_TRUE(std::filesystem::equivalent(emt_plant_config(load_scenario(averaged_from_here)).feeder_master_file,
                                          shipped_feeder));

  std::ofstream(dir / "own.yaml") << "extends: " << kScenario << "\nplant: {emt: {feeder: ieee123/Missing.dss}}\n";
  try {
    emt_plant_config(load_scenario((dir / "own.yaml").string()));
    ADD_FAILURE() << "a missing feeder was not refused";
  } catch (const InputError& e) {
    EXPECT_NE(e.problem().find((dir / "ieee123/Missing.dss").string()), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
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
  expect_input_error(variant("{id: 1, mg: 1, bus: \"8\",   rating_kva: 1000, p_star_kw: 380.4, q_star_kvar: 210.4}",
                             "{id: 1, mg: 1, bus: \"8\",   rating_kva: 1000}"),
                     "ibrs[0]", "p_star_kw");
  expect_input_error(variant("kappa_s: 0.1", "kapa_s: 0.1"), "agents.paper.dapi.kapa_s", "unknown field");
  expect_input_error(variant("name: \"72-76\"", "name: \"72-77\""), "breakers[4].name", "not a breaker");
  expect_input_error(variant("bus: \"105\"", "bus: \"nowhere\""), "ibrs[6].bus",
                     "PCC bus nowhere is not a bus of the feeder");
}

// What the layout check finds about an IBR's own bus is named at that IBR, and the feeder's and
// the taps' problems at their own fields.
TEST(PaperScenario, BusFeederAndTapProblemsNameTheirField) {
  expect_input_error(variant("bus: \"8\"", "bus: \"12\""), "ibrs[0].bus", "PCC bus 12 has no phase 1");
  expect_input_error(variant("bus: \"25\"", "bus: \"8\""), "ibrs[1].bus", "PCC bus 8 is not one of its buses");
  expect_input_error(variant("ieee123/IEEE123Master.dss", "ieee123/SOURCE.md"), "plant.emt.feeder", "SOURCE.md:");
  expect_input_error(variant("    # regulator_taps:", "    regulator_taps: \"creg1a=17\"\n    #"),
                     "plant.emt.regulator_taps", "step 17 is outside");
}

// The relays and agents take a breaker's sides from the scenario, the plant from its layout.
TEST(PaperScenario, BreakerSidesMustBeTheLayouts) {
  expect_input_error(variant("name: \"13-18\",  mg_a: 1, mg_b: 2", "name: \"13-18\",  mg_a: 1, mg_b: 3"),
                     "breakers[0]", "joins mg1 and mg2 in the EMT plant's NMG layout, not mg1 and mg3");
  const std::string swapped = variant("name: \"13-18\",  mg_a: 1, mg_b: 2", "name: \"13-18\",  mg_a: 2, mg_b: 1");
  EXPECT_NO_THROW(check_models(load_scenario(swapped)));  // a breaker has no direction
  std::filesystem::remove(swapped);
}

}  // namespace
}  // namespace nmg::models
