// On-demand shorts (`nmg fault DIR short`): the scenario's fault_points, and a request
// checked against them, each problem an InputError naming the option.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nmg/core/input_error.h"
#include "nmg/scenario/on_demand_short.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg {
namespace {

const std::string kBase = NMG_SOURCE_DIR "/configs/standin_7mg.yaml";

Scenario with_points(const std::string& name, const std::string& yaml) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) / name).string();
  std::ofstream(path) << "extends: " << kBase << "\n" << yaml << "\n";
  return load_scenario(path);
}

// The InputError's field and problem, or "" if it went through.
std::pair<std::string, std::string> refusal(const Scenario& s, const OnDemandShortOptions& o) {
  try {
    (void)make_on_demand_short(s, o, "(command line)");
  } catch (const InputError& e) {
    return {e.field(), e.problem()};
  }
  return {};
}

TEST(OnDemandShort, FaultPointsAreReadInLowerCaseAndOnlyOnce) {
  const Scenario s = with_points("points.yaml", "fault_points: [\"60\", \"13\", \"61S\"]\n");
  EXPECT_EQ(s.faults.fault_points, (std::vector<std::string>{"60", "13", "61s"}));
  EXPECT_EQ(fault_point_index(s, "61S"), 2u);
  EXPECT_EQ(fault_point_index(s, "67"), std::nullopt);
  try {
    (void)with_points("twice.yaml", "fault_points: [\"60\", \"60\"]\n");
    ADD_FAILURE() << "a bus declared twice was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field().rfind("fault_points[1]", 0), 0u) << e.field();
    EXPECT_NE(e.problem().find("declared twice"), std::string::npos) << e.problem();
  }
}

TEST(OnDemandShort, ARequestAtADeclaredBusBecomesTheShortItDescribes) {
  const Scenario s = with_points("points_ok.yaml", "fault_points: [\"60\"]\n");
  const OnDemandShort r = make_on_demand_short(
      s, {.bus = "60", .phases = "ag", .r_ohm = 0.01, .r_ground_ohm = 0.1, .duration_s = 0.1}, "(command line)");
  EXPECT_EQ(r.fault.bus, "60");
  EXPECT_EQ(r.fault.phases, (std::array<bool, 3>{true, false, false}));
  EXPECT_TRUE(r.fault.grounded);
  EXPECT_DOUBLE_EQ(r.fault.r_ohm, 0.01);
  EXPECT_DOUBLE_EQ(r.fault.r_ground_ohm, 0.1);
  EXPECT_EQ(r.duration_ns, 100'000'000);
  // No duration: it stays to the end of the run, as a scheduled short without until_s.
  EXPECT_FALSE(make_on_demand_short(s, {.bus = "60", .phases = "abc"}, "(command line)").duration_ns);
}

TEST(OnDemandShort, AnUndeclaredBusIsRefusedWithWhereToDeclareIt) {
  const Scenario s = with_points("points_bad.yaml", "fault_points: [\"60\", \"13\"]\n");
  const auto [field, problem] = refusal(s, {.bus = "67", .phases = "ag"});
  EXPECT_EQ(field, "--bus");
  EXPECT_NE(problem.find("'67'"), std::string::npos) << problem;
  EXPECT_NE(problem.find("declare it in the scenario's fault_points"), std::string::npos) << problem;
  EXPECT_NE(problem.find("declared: 60, 13"), std::string::npos) << problem;
  // A scenario with none says so.
  EXPECT_NE(refusal(with_points("no_points.yaml", ""), {.bus = "60", .phases = "ag"}).second.find("declared: none"),
            std::string::npos);
}

TEST(OnDemandShort, BadOptionsAreRefusedNamingTheOption) {
  const Scenario s = with_points("points_opts.yaml", "fault_points: [\"60\"]\n");
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "a"}).first, "--phases");  // one phase needs g
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "aag"}).first, "--phases");
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "x"}).first, "--phases");
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "ag", .r_ohm = -1.0}).first, "--r-ohm");
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "bc", .r_ground_ohm = 0.1}),
            (std::pair<std::string, std::string>{"--r-ground-ohm", "not used by a fault without g"}));
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "ag", .r_ground_ohm = -0.1}).first, "--r-ground-ohm");
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "ag", .duration_s = 0.0}).first, "--duration-s");
  EXPECT_EQ(refusal(s, {.bus = "60", .phases = "ag", .duration_s = -2.0}).first, "--duration-s");
}

}  // namespace
}  // namespace nmg
