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
// The second NMG: IEEE 34 as four microgrids (docs/ieee34_nmg.md).
const std::string kIeee34 = std::string(NMG_SOURCE_DIR) + "/configs/ieee34_nmg4.yaml";
const std::string kIeee34Averaged = std::string(NMG_SOURCE_DIR) + "/configs/ieee34_nmg4_averaged.yaml";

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

INSTANTIATE_TEST_SUITE_P(EveryCase, ShippedPaperScenario,
                         ::testing::Values(kScenario, kAveraged, kIeee34, kIeee34Averaged));

class ShippedFeederCase : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedFeederCase, ServedLoadIsTheFeedersNominalLoadWithinTenPercent) {
  const emt_plant::EmtPlantConfig plant = emt_plant_config(load_scenario(GetParam()));
  const std::map<std::string, MicrogridLoad> nominal = nominal_loads(plant);
  for (const emt_plant::ServedLoad& load : emt_plant::islanded_served_load(plant)) {
    // Constant-impedance loads at a PCC held at 1 pu see 0.94-1.01 pu (MG6's capacitors
    // raise it; IEEE 34's mg2 1.02 pu), and the lines add their losses: P within 10 % of the
    // nominal sum.
    EXPECT_NEAR(load.p_w / nominal.at(load.microgrid).p_w, 1.0, 0.10) << load.microgrid;
    EXPECT_GT(load.v_pcc_pu, 0.9) << load.microgrid;
    EXPECT_LT(load.v_pcc_pu, 1.05) << load.microgrid;
  }
}

INSTANTIATE_TEST_SUITE_P(BothFeeders, ShippedFeederCase, ::testing::Values(kScenario, kIeee34));

TEST(PaperScenario, PassesTheModelChecksWithTheBriefsBreakersInOrder) {
  const Scenario s = load_scenario(kScenario);
  EXPECT_NO_THROW(check_models(s));
  // BRIEF section 3's order: the breaker topic's ids 1-6, from the layout file's order.
  const std::vector<std::string> brief{"13-18", "13-152", "18-135", "60-160", "72-76", "97-197"};
  EXPECT_EQ(emt_plant_config(s).breaker_ids, brief);
  for (std::size_t k = 0; k < brief.size(); ++k) {
    EXPECT_EQ(s.breakers[k].id, k + 1);
    EXPECT_EQ(s.breakers[k].name, brief[k]);
  }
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

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string test_suffix() { return std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + ".yaml"; }
const std::string kLayoutVariant = "ieee123/.test_layout_";

// A copy of the shipped scenario with one text replaced, next to it (relative paths hold).
std::string variant(const std::string& from, const std::string& to) {
  const std::string path = std::string(NMG_SOURCE_DIR) + "/configs/.test_variant_" + test_suffix();
  std::ofstream(path) << replaced(read_text(kScenario), from, to);
  return path;
}

// The shipped scenario on a copy of its layout file with one text replaced.
std::string layout_variant(const std::string& from, const std::string& to) {
  const std::string configs = std::string(NMG_SOURCE_DIR) + "/configs/";
  std::ofstream(configs + kLayoutVariant + test_suffix())
      << replaced(read_text(configs + "ieee123/nmg7_layout.yaml"), from, to);
  return variant("layout: ieee123/nmg7_layout.yaml", "layout: " + kLayoutVariant + test_suffix());
}

// The error names `file` (the scenario's or its layout's), the field and the problem.
void expect_input_error(const std::string& path, const std::string& field, const std::string& problem,
                        const std::string& file = ".yaml") {
  try {
    check_models(load_scenario(path));
    ADD_FAILURE() << "no error for " << field;
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find(file), std::string::npos) << e.what();
    EXPECT_NE(e.field().find(field), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
  std::filesystem::remove(std::string(NMG_SOURCE_DIR) + "/configs/" + kLayoutVariant + test_suffix());
}

TEST(PaperScenario, BadModelSectionsNameTheFieldAndTheProblem) {
  expect_input_error(variant("bridge: switching", "bridge: swiching"), "plant.emt.bridge", "averaged or switching");
  expect_input_error(variant("ieee123/IEEE123Master.dss", "ieee123/missing.dss"), "plant.emt.feeder", "does not exist");
  expect_input_error(variant("{id: 1, p_star_kw: 380.4, q_star_kvar: 210.4}", "{id: 1}"), "ibrs", "IBR 1 needs p_star_kw");
  expect_input_error(variant("kappa_s: 0.1", "kapa_s: 0.1"), "agents.paper.dapi.kapa_s", "unknown field");
}

// What the layout check finds is named at the layout file's field, and the feeder's and the
// taps' problems at the scenario's.
TEST(PaperScenario, LayoutFeederAndTapProblemsNameTheirFileAndField) {
  const std::string layout = ".test_layout_" + test_suffix();
  expect_input_error(layout_variant("inverter: {bus: \"8\"}", "inverter: {bus: \"12\"}"),
                     "microgrids[0].inverter.bus (line", "PCC bus 12 has no phase 1", layout);
  expect_input_error(layout_variant("inverter: {bus: \"25\"}", "inverter: {bus: \"8\"}"), "microgrids[1].inverter.bus",
                     "PCC bus 8 is not one of its buses", layout);
  expect_input_error(layout_variant("inverter: {bus: \"105\"}", "inverter: {bus: \"nowhere\"}"),
                     "microgrids[6].inverter.bus", "PCC bus nowhere is not a bus of the feeder", layout);
  expect_input_error(layout_variant("mg_a: mg1, mg_b: mg2,", "mg_a: mg1, mg_b: mg3,"), "breakers[0].bus_b (line",
                     "breaker 13-18: bus 18 is in microgrid mg2, not in mg3", layout);
  expect_input_error(variant("ieee123/IEEE123Master.dss", "ieee123/SOURCE.md"), "plant.emt.feeder", "SOURCE.md:");
  expect_input_error(variant("    # regulator_taps:", "    regulator_taps: \"creg1a=17\"\n    #"),
                     "plant.emt.regulator_taps", "step 17 is outside");
}

// The layout is the one source of what it holds: the scenario may not restate it.
TEST(PaperScenario, TheScenarioCannotRestateTheLayout) {
  expect_input_error(variant("{id: 1, p_star_kw", "{id: 1, bus: \"8\", p_star_kw"), "ibrs[0].bus", "is the layout's");
  expect_input_error(variant("ibrs:\n", "microgrids: [{id: 1, name: MG1}]\nibrs:\n"), "microgrids", "is the layout's");
  expect_input_error(variant("t_com_ms: 1000", "t_com_ms: 1000\n  graph: mg_adjacency"), "communication.graph",
                     "is the layout's");
  expect_input_error(variant("{id: 7, p_star_kw", "{id: 8, p_star_kw"), "ibrs[6].id", "the layout has IBRs 1..7");
}

}  // namespace
}  // namespace nmg::models
