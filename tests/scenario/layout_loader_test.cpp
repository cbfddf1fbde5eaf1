// The NMG layout file and what a scenario derives from it: ids in the layout's order, the
// inverters' buses and ratings, the breakers and the communication graph (docs/scenario.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nmg/core/input_error.h"
#include "nmg/scenario/layout_loader.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg {
namespace {

const std::string kLayout = NMG_SOURCE_DIR "/configs/ieee123/nmg7_layout.yaml";

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A scenario on the layout, with nothing else the layout decides.
std::string scenario_on(const std::string& layout, const std::string& name) {
  return write_temp(name, "name: on a layout\nlayout: " + layout + "\n");
}

// The stand-in scenario writes the same seven microgrids and six breakers out as lists: the
// layout's derivation must give the same topology and graph (an independent record of it).
TEST(LayoutScenario, TheShippedLayoutGivesTheStandinScenariosTopology) {
  const Scenario lists = load_scenario(NMG_SOURCE_DIR "/configs/standin_7mg.yaml");
  const Scenario s = load_scenario(scenario_on(kLayout, "on_layout.yaml"));
  ASSERT_TRUE(s.layout.has_value());
  ASSERT_EQ(s.microgrids.size(), lists.microgrids.size());
  ASSERT_EQ(s.ibrs.size(), lists.ibrs.size());
  for (std::size_t k = 0; k < s.ibrs.size(); ++k) {
    EXPECT_EQ(s.ibrs[k].id, lists.ibrs[k].id);
    EXPECT_EQ(s.ibrs[k].mg, lists.ibrs[k].mg);
    EXPECT_EQ(s.ibrs[k].rating_va, 1.0e6);
  }
  EXPECT_EQ(s.ibrs[0].bus, "8");
  EXPECT_EQ(s.ibrs[6].bus, "105");
  ASSERT_EQ(s.breakers.size(), lists.breakers.size());
  for (std::size_t k = 0; k < s.breakers.size(); ++k) {
    EXPECT_EQ(s.breakers[k].id, lists.breakers[k].id);
    EXPECT_EQ(s.breakers[k].name, lists.breakers[k].name);
    EXPECT_EQ(s.breakers[k].mg_a, lists.breakers[k].mg_a);
    EXPECT_EQ(s.breakers[k].mg_b, lists.breakers[k].mg_b);
    EXPECT_FALSE(s.breakers[k].initially_closed);
  }
  EXPECT_EQ(s.communication.edges, lists.communication.edges);
}

TEST(LayoutScenario, AnExplicitGraphAndPerInverterValuesAreTheLayouts) {
  const std::string layout = write_temp("explicit_layout.yaml", "extends: " + kLayout + R"(
inverter_defaults: {rating_kva: 500, transformer: {hv_kv: 24.9}}
microgrids:
  - {name: a, buses: ["1"], inverter: {bus: "1", transformer: {x_percent: 6.0}}}
  - {name: b, buses: ["2"], inverter: {bus: "2", rating_kva: 750}}
  - {name: c, buses: ["3"], inverter: {bus: "3"}}
breakers:
  - {name: ab, mg_a: a, mg_b: b, bus_a: "1", bus_b: "2", switch_line: s1, closed: true}
communication: {graph: explicit, edges: [[c, a], [a, b]]}
)");
  const feeder::NmgLayout l = load_nmg_layout(layout);
  ASSERT_EQ(l.microgrids.size(), 3u);
  EXPECT_EQ(l.microgrids[0].rating_kva, 500.0);
  EXPECT_EQ(l.microgrids[0].transformer.hv_kv, 24.9);
  EXPECT_EQ(l.microgrids[0].transformer.x_percent, 6.0);
  EXPECT_EQ(l.microgrids[0].transformer.lv_kv, 0.48);  // the built-in default
  EXPECT_EQ(l.microgrids[1].rating_kva, 750.0);
  EXPECT_EQ(l.microgrids[1].transformer.x_percent, 5.0);
  EXPECT_EQ(l.where("microgrids[1].inverter.rating_kva"), "microgrids[1].inverter.rating_kva (line 5)");

  const Scenario s = load_scenario(scenario_on(layout, "on_explicit.yaml"));
  EXPECT_EQ(s.communication.edges, (std::vector<std::pair<std::uint16_t, std::uint16_t>>{{3, 1}, {1, 2}}));
  ASSERT_EQ(s.breakers.size(), 1u);
  EXPECT_TRUE(s.breakers[0].initially_closed);
  EXPECT_EQ(s.ibrs[1].rating_va, 7.5e5);
}

TEST(LayoutScenario, ARelativeLayoutIsTakenFromTheScenariosFolder) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / "layout_here";
  std::filesystem::create_directories(dir / "sub");
  std::filesystem::copy_file(kLayout, dir / "sub" / "l.yaml", std::filesystem::copy_options::overwrite_existing);
  std::ofstream(dir / "s.yaml") << "name: relative\nlayout: sub/l.yaml\n";
  EXPECT_EQ(load_scenario((dir / "s.yaml").string()).microgrids.size(), 7u);
  std::filesystem::remove_all(dir);
}

// Each error names the layout file (with the scenario it is the layout of), the field and its line.
TEST(LayoutScenario, BadLayoutFieldsNameTheLayoutFileTheFieldAndTheLine) {
  const std::string layout = write_temp("bad_layout.yaml", "extends: " + kLayout + "\ncommunication: {graph: ring}\n");
  const std::string scenario = scenario_on(layout, "on_bad.yaml");
  try {
    load_scenario(scenario);
    FAIL() << "a bad graph was accepted";
  } catch (const InputError& e) {
    const std::string file = std::filesystem::path(layout).lexically_normal().string();
    EXPECT_EQ(e.file().substr(0, file.size()), file) << e.what();
    EXPECT_TRUE(e.file().ends_with(" (the layout of " + scenario + ")")) << e.what();
    EXPECT_EQ(e.field(), "communication.graph (line 2)");
    EXPECT_NE(e.problem().find("must be mg_adjacency or explicit, not 'ring'"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace nmg
