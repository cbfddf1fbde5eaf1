// IEEE 37 against the published line-to-line voltage profile (issue 15): 4 decimals in pu of
// 4.8 kV (0.48 kV at 775), 2 in degrees, angles relative to V_ab at 799. The OpenDSS model is
// read unchanged; tests/data/ieee37_*.dss put it in the published solution's conditions.
#include "published_profile.hpp"

#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace nmg::powerflow {
namespace {

const std::filesystem::path kData = std::filesystem::path(NMG_SOURCE_DIR) / "tests" / "data";

// The published final taps of RG7 (../shared/data/ieee37/published): A-B 7, C-B 4.
const network::TapSteps kPublishedTaps{{"creg1a", 7}, {"creg1c", 4}};

// RG7 is the regulators' output bus 799r; XF7, the transformer's secondary terminal, is no bus.
const std::map<std::string, std::string> kBusOf{{"RG7", "799r"}, {"XF7", ""}};

testing::Difference against_published(const std::string& wrapper, const network::TapSteps& taps = kPublishedTaps) {
  network::Network net = network::read_opendss(kData / wrapper);
  network::set_regulator_taps(net, taps);
  const PowerFlowResult r = solve(net);
  const auto published = testing::read_published_profile(kData / "ieee37_published_voltages.csv");
  const testing::Difference d = testing::compare_profile(r, published, kBusOf, true, 0.0);
  std::cout << wrapper << ": " << d.compared << " node-phases, worst " << d.v_pu << " pu at " << d.v_at << ", "
            << d.angle_deg << " deg at " << d.angle_at << "\n";
  return d;
}

// Every one of the 114 published values, to the table's rounding (5e-5 pu, 0.005 deg) plus
// 1e-5 pu / 0.001 deg.
constexpr double kVTolerance = 6e-5, kAngleTolerance = 0.006;

TEST(Ieee37Published, WithConstantCurrentLoadsEveryLineToLineVoltageMatchesToTheRounding) {
  const testing::Difference d = against_published("ieee37_ieee_data.dss");
  EXPECT_EQ(d.compared, 114);
  EXPECT_LT(d.v_pu, kVTolerance) << d.v_at;
  EXPECT_LT(d.angle_deg, kAngleTolerance) << d.angle_at;
}

// The model's own constant-current loads (model 4, Q ~ V^2): 7e-5 pu, 0.0063 deg.
TEST(Ieee37Published, TheModelsExponentialLoadsDifferBarelyFromConstantCurrent) {
  const testing::Difference d = against_published("ieee37_published_conditions.dss");
  EXPECT_LT(d.v_pu, 1e-4) << d.v_at;
  EXPECT_LT(d.angle_deg, 0.01) << d.angle_at;
}

// Negative control: one regulator step off on A-B moves the profile by about a step (6e-3 pu).
TEST(Ieee37Published, OneTapStepOffIsFarOutsideTheTolerance) {
  const testing::Difference d = against_published("ieee37_ieee_data.dss", {{"creg1a", 6}, {"creg1c", 4}});
  EXPECT_GT(d.v_pu, 50 * kVTolerance);
}

}  // namespace
}  // namespace nmg::powerflow
