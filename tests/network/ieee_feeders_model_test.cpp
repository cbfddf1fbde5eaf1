// The shipped IEEE feeders read into the model with the element counts and totals of the IEEE
// PES tables (configs/ieee123/SOURCE.md), not with numbers taken from this reader.
#include "nmg/network/opendss_reader.hpp"

#include <gtest/gtest.h>

#include <filesystem>

namespace nmg::network {
namespace {

std::filesystem::path configs() { return std::filesystem::path(NMG_SOURCE_DIR) / "configs"; }

TEST(Ieee123Model, HasTheSpotLoadsOfTheIeeeTable) {
  const Network n = read_opendss(configs() / "ieee123" / "IEEE123Master.dss");
  // IEEE spot-load table: 85 load points (91 OpenDSS loads, the delta 3-phase points split per
  // phase) totalling 3490 kW and 1920 kvar.
  EXPECT_EQ(n.loads.size(), 91u);
  double p = 0.0, q = 0.0;
  for (const Load& l : n.loads) {
    p += l.p_w;
    q += l.q_var;
  }
  EXPECT_NEAR(p, 3490e3, 1e-6);
  EXPECT_NEAR(q, 1920e3, 1e-6);
}

TEST(Ieee123Model, HasTheLinesSwitchesCapacitorsAndRegulatorsOfTheFeeder) {
  const Network n = read_opendss(configs() / "ieee123" / "IEEE123Master.dss");
  // 118 line segments of the IEEE line table (incl. 51-151) plus the 8 switches as short lines.
  EXPECT_EQ(n.lines.size(), 126u);
  // Capacitors 600 kvar at 83 and 50 kvar at each of 88a, 90b, 92c.
  ASSERT_EQ(n.capacitors.size(), 4u);
  double kvar = 0.0;
  for (const Capacitor& c : n.capacitors) kvar += c.kvar_rated;
  EXPECT_NEAR(kvar, 750.0, 1e-9);
  // Regulators: RG1 (3-phase ganged), RG2 (A), RG3 (A, C), RG4 (A, B, C), plus transformer XFM1.
  EXPECT_EQ(n.transformers.size(), 8u);
  EXPECT_EQ(n.regulators.size(), 7u);
  ASSERT_NE(n.find_regulator("creg4c"), nullptr);
  EXPECT_EQ(n.find_regulator("CREG4C")->transformer, "reg4c");
  EXPECT_NEAR(n.find_regulator("creg4c")->r_v, 0.2, 1e-12);  // its own R, not creg4a's (like= then override)
  // L81 as OpenDSS has it: 0.175 kft (the IEEE line table says 475 ft, SOURCE.md).
  Network copy = n;
  ASSERT_NE(copy.find_line("l81"), nullptr);
  EXPECT_NEAR(*copy.find_line("l81")->length_m, 175 * 0.3048, 1e-9);
  // Voltage bases: 4.16 kV everywhere but the 480 V secondary of XFM1.
  for (const Bus& b : n.buses) EXPECT_NEAR(b.base_kv_ll, b.name == "610" ? 0.48 : 4.16, 1e-12) << b.name;
  // Phases of a lateral: 2 is on phase b only, 26 on a and c.
  EXPECT_EQ(n.find_bus("2")->nodes, (std::vector<int>{2}));
  EXPECT_EQ(n.find_bus("26")->nodes, (std::vector<int>{1, 3}));
}

TEST(Ieee123Model, SwitchVariantMarksSwitchesAndOpensTheTies) {
  const Network n = read_opendss(configs() / "ieee123" / "IEEE123Switches.dss");
  Network copy = n;
  EXPECT_TRUE(copy.find_line("sw1")->is_switch);
  EXPECT_TRUE(copy.find_line("sw1")->closed);
  EXPECT_FALSE(copy.find_line("sw7")->closed);  // 151-300 normally open
  EXPECT_FALSE(copy.find_line("sw8")->closed);  // 54-94 normally open
}

TEST(Ieee13Model, ReadsTheSecondFeederWithRpnBlockCommentsAndShortCircuitSource) {
  const Network n = read_opendss(configs() / "ieee13" / "IEEE13Nodeckt.dss");
  EXPECT_EQ(n.loads.size(), 15u);
  EXPECT_EQ(n.capacitors.size(), 2u);
  EXPECT_EQ(n.lines.size(), 12u);
  EXPECT_EQ(n.transformers.size(), 5u);
  EXPECT_EQ(n.regulators.size(), 3u);
  Network copy = n;
  // XHL=(8 1000 /) is 0.008 %.
  EXPECT_NEAR(copy.find_transformer("sub")->xhl_percent, 0.008, 1e-15);
  // Line 650632: 2000 ft of mtx601 (ohm per mile): R11 = 0.3465 * 2000 / 5280.
  EXPECT_NEAR(copy.find_line("650632")->r_ohm(0, 0), 0.3465 * 2000.0 / 5280.0, 1e-12);
  EXPECT_NEAR(copy.find_bus("634")->base_kv_ll, 0.48, 1e-12);
}

}  // namespace
}  // namespace nmg::network
