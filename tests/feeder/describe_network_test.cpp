// The network -> EMT circuit mapping: element counts against the IEEE 123 tables, and errors.
#include <gtest/gtest.h>

#include "feeder_test_support.hpp"
#include "nmg/feeder/describe_network.hpp"
#include "nmg/network/opendss_reader.hpp"

namespace nmg::feeder::test {
namespace {

TEST(DescribeNetwork, Ieee123HasEveryElementOfTheFeeder) {
  const CircuitDescription d = describe_network(ieee123_at_published_taps());
  // IEEE 123 in OpenDSS: 126 lines of which 8 are switches (Sw1-Sw8), plus the source
  // impedance; 91 loads and 4 capacitors; 7 regulator units (reg1a three-phase, reg2a, reg3a,
  // reg3c, reg4a, reg4b, reg4c single-phase) and XFM1.
  EXPECT_EQ(d.lines.size(), 118u + 1u);
  EXPECT_EQ(d.switches.size(), 8u);
  EXPECT_EQ(d.shunts.size(), 91u + 4u);
  EXPECT_EQ(d.transformers.size(), 8u);
  EXPECT_EQ(d.sources.size(), 1u);
  // Only XFM1 has an anti-floating conductance (the regulators have ppm = 0): 6 nodes.
  EXPECT_EQ(d.resistors.size(), 6u);
}

TEST(DescribeNetwork, HoldingOpenALineThatIsNoSwitchNamesIt) {
  AssemblyOptions o;
  o.open_switches = {"L1"};
  try {
    describe_network(ieee123_at_published_taps(), o);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line.l1: asked to hold open"), std::string::npos) << e.what();
  }
}

TEST(DescribeNetwork, SwitchHeldOpenIsOpen) {
  AssemblyOptions o;
  o.open_switches = {"Sw1"};
  const CircuitDescription d = describe_network(ieee123_at_published_taps(), o);
  EXPECT_FALSE(d.switch_named("line.sw1").closed);
  EXPECT_TRUE(d.switch_named("line.sw2").closed);
}

TEST(DescribeNetwork, SourceWithoutReactanceIsAnError) {
  const network::Network net = network::read_opendss_text(
      "New Circuit.t basekv=4.16 bus1=a r1=1 x1=0 r0=1 x0=0\n"
      "New Load.l bus1=a phases=3 kV=4.16 kW=100 kvar=10\n",
      "inline.dss");
  try {
    describe_network(net);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("vsource.source: needs a series reactance"), std::string::npos) << e.what();
  }
}

TEST(DescribeNetwork, LineWithoutReactanceButWithCapacitanceIsAnError) {
  const network::Network net = network::read_opendss_text(
      "New Circuit.t basekv=4.16 bus1=a\n"
      "New Line.bad bus1=a bus2=b r1=0.1 x1=0 r0=0.1 x0=0 c1=10 c0=10 length=1\n",
      "inline.dss");
  EXPECT_THROW(
      {
        try {
          describe_network(net);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("line.bad: series reactance must be > 0"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
}

}  // namespace
}  // namespace nmg::feeder::test
