#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace nmg::network {
namespace {

const char* kFeeder =
    "New Circuit.t basekv=4.16 bus1=a\n"
    "new transformer.reg4a phases=1 windings=2 buses=[a.1 b.1] conns=[wye wye] kvs=[2.402 2.402] kvas=[2000 2000]\n"
    "new regcontrol.creg4a transformer=reg4a winding=2 vreg=124 band=2 ptratio=20 ctprim=300 R=0.6 X=1.3\n"
    "new transformer.t2 phases=1 windings=2 buses=[a.2 c.2] kvs=[2.402 2.402] kvas=[2000 2000]\n";

TEST(RegulatorTaps, StepsOfFiveEighthsPercentOnTheControlledWinding) {
  Network n = read_opendss_text(kFeeder, "reg.dss");
  // OpenDSS default range 0.9..1.1 in 32 steps: 0.00625 pu a step (IEEE 123 document's step too).
  set_regulator_taps(n, parse_tap_steps("CREG4A=8, t2=-3"));
  EXPECT_NEAR(n.find_transformer("reg4a")->windings[1].tap, 1.05, 1e-12);
  EXPECT_NEAR(n.find_transformer("reg4a")->windings[0].tap, 1.0, 0.0);
  EXPECT_NEAR(n.find_transformer("t2")->windings[1].tap, 1.0 - 3 * 0.00625, 1e-12);
}

TEST(RegulatorTaps, UnknownNameOrStepOutsideTheRangeIsAnError) {
  Network n = read_opendss_text(kFeeder, "reg.dss");
  EXPECT_THROW(set_regulator_taps(n, {{"nope", 1}}), std::invalid_argument);
  EXPECT_THROW(set_regulator_taps(n, {{"creg4a", 17}}), std::invalid_argument);
  EXPECT_NO_THROW(set_regulator_taps(n, {{"creg4a", 16}}));
}

TEST(RegulatorTaps, MalformedTapListIsAnError) {
  EXPECT_THROW(parse_tap_steps("creg4a"), std::invalid_argument);
  EXPECT_THROW(parse_tap_steps("creg4a=1.5"), std::invalid_argument);
  EXPECT_THROW(parse_tap_steps("=3"), std::invalid_argument);
  EXPECT_EQ(parse_tap_steps(" a=+2,b=-1 ").size(), 2u);
}

}  // namespace
}  // namespace nmg::network
