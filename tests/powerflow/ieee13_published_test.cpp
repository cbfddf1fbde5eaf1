// IEEE 13 against the published voltage profile (issue 15): Kersting's RDAP solution, 4 decimals
// in pu and 2 in degrees. The OpenDSS model is read unchanged; tests/data/ieee13_*.dss edit it,
// step by step, to the published solution's conditions and then to the IEEE document's data.
#include "published_profile.hpp"

#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace nmg::powerflow {
namespace {

const std::filesystem::path kSource(NMG_SOURCE_DIR);
const std::filesystem::path kData = kSource / "tests" / "data";

// The published final taps of RG60 (../shared/data/ieee13/published), steps of 0.00625 pu.
const network::TapSteps kPublishedTaps{{"reg1", 10}, {"reg2", 8}, {"reg3", 11}};

// Published nodes and their OpenDSS buses: RG60 is the regulators' output bus; XFXFM1, the
// transformer's secondary terminal, is no OpenDSS bus (equal to 634 within 1e-4 pu).
const std::map<std::string, std::string> kBusOf{{"RG60", "rg60"}, {"XFXFM1", ""}};

testing::Difference against_published(const std::filesystem::path& master) {
  network::Network net = network::read_opendss(master);
  network::set_regulator_taps(net, kPublishedTaps);
  const PowerFlowResult r = solve(net);
  const auto published = testing::read_published_profile(kData / "ieee13_published_voltages.csv");
  const testing::Difference d = testing::compare_profile(r, published, kBusOf, false, 0.0);
  std::cout << master.filename().string() << ": " << d.compared << " node-phases, worst " << d.v_pu << " pu at "
            << d.v_at << ", " << d.angle_deg << " deg at " << d.angle_at << "\n";
  return d;
}

// The table's switch 671-692 is not ideal: it prints 692 a 0.01 deg and 692 c 1e-4 pu off 671,
// which a closed switch (1e-4 ohm here) cannot give; 692 and the 675 behind it carry that.
bool behind_the_switch(const std::string& node) { return node == "692" || node == "675"; }

// With the IEEE data, every one of the 35 published node-phases: 1.2e-4 pu (the table prints 4
// decimals) and 0.006 deg (2 decimals); behind the switch 2e-4 pu and 0.015 deg.
TEST(Ieee13Published, WithTheIeeeDataEveryNodePhaseMatchesThePublishedProfile) {
  const testing::Difference d = against_published(kData / "ieee13_ieee_data.dss");
  EXPECT_EQ(d.compared, 35);
  for (const testing::NodeDifference& n : d.each) {
    const bool far = behind_the_switch(n.node);
    EXPECT_LT(std::abs(n.v_pu), far ? 2e-4 : 1.2e-4) << n.node << " phase " << n.phase;
    EXPECT_LT(std::abs(n.angle_deg), far ? 0.015 : 0.006) << n.node << " phase " << n.phase;
  }
}

// The OpenDSS model as shipped (published taps, its own source and regulators; then the
// published conditions): the lumped distributed load at 670 is what keeps it 1.3-1.6e-3 pu off
// at 675 c. The same comparison then fails the tolerance above: the test can fail.
TEST(Ieee13Published, TheShippedModelDiffersByItsLumpedDistributedLoad) {
  const testing::Difference shipped = against_published(kSource / "configs" / "ieee13" / "IEEE13Nodeckt.dss");
  const testing::Difference conditions = against_published(kData / "ieee13_published_conditions.dss");
  for (const testing::Difference* d : {&shipped, &conditions}) {
    EXPECT_EQ(d->v_at, "675.c");
    EXPECT_GT(d->v_pu, 1e-3);
    EXPECT_LT(d->v_pu, 2e-3);
    EXPECT_LT(d->angle_deg, 0.1);
  }
}

}  // namespace
}  // namespace nmg::powerflow
