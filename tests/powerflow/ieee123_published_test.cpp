// Acceptance test of issue 3: the IEEE 123-node feeder with the regulators at the taps the
// IEEE PES document publishes reproduces the document's node voltages.
#include "nmg/network/opendss_reader.hpp"
#include "nmg/powerflow/powerflow.hpp"
#include "published_profile.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

namespace nmg::powerflow {
namespace {

const std::filesystem::path kSource(NMG_SOURCE_DIR);

// Final tap positions printed in the IEEE 123 node test feeder document (results of 2004).
network::TapSteps published_taps() { return network::ieee123_published_taps(); }

struct Published {
  std::string node, bus;
  int phase = 0;
  double v_pu = 0.0, angle_deg = 0.0;
};

std::vector<Published> published_voltages() {
  std::vector<Published> rows;
  const auto csv = kSource / "tests" / "data" / "ieee123_published_voltages.csv";
  for (std::string line : testing::published_data_lines(csv)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    Published p;
    fields >> p.node >> p.bus >> p.phase >> p.v_pu >> p.angle_deg;
    rows.push_back(p);
  }
  return rows;
}

struct Worst {
  double v_pu = 0.0, angle_deg = 0.0;
  std::string v_at, angle_at;
};

Worst compare(const PowerFlowResult& r, const std::vector<Published>& rows, double v_tol, double angle_tol) {
  Worst w;
  for (const Published& p : rows) {
    const NodeVoltage& v = r.at(p.bus, p.phase);
    const double dv = std::abs(v.magnitude_pu() - p.v_pu);
    const double da = std::abs(std::remainder(v.angle_deg() - p.angle_deg, 360.0));
    EXPECT_LT(dv, v_tol) << p.node << " phase " << p.phase << ": " << v.magnitude_pu() << " vs " << p.v_pu;
    EXPECT_LT(da, angle_tol) << p.node << " phase " << p.phase << ": " << v.angle_deg() << " vs " << p.angle_deg;
    if (dv > w.v_pu) w = {dv, w.angle_deg, p.node + "." + std::to_string(p.phase), w.angle_at};
    if (da > w.angle_deg) w = {w.v_pu, da, w.v_at, p.node + "." + std::to_string(p.phase)};
  }
  return w;
}

PowerFlowResult run(const char* master) {
  PowerFlowOptions o;
  o.feeder = kSource / "configs" / "ieee123" / master;
  o.taps = published_taps();
  return run_powerflow(o);
}

// Tolerances of issue 3: 0.002 pu and 0.2 degrees on every published node-phase (268 of them;
// the document prints 4 decimals in pu and 2 in degrees).
TEST(Ieee123Published, ReproducesPublishedIeee123NodeVoltages) {
  const std::vector<Published> rows = published_voltages();
  ASSERT_EQ(rows.size(), 268u);
  const PowerFlowResult r = run("IEEE123Master_IEEElengths.dss");
  const Worst w = compare(r, rows, 0.002, 0.2);
  std::cout << "IEEE 123 vs published: max |dV| " << w.v_pu << " pu at " << w.v_at << ", max |dangle| "
            << w.angle_deg << " deg at " << w.angle_at << ", " << r.iterations << " iterations, "
            << r.solve_seconds * 1e3 << " ms\n";
  RecordProperty("max_dv_pu", std::to_string(w.v_pu));
  RecordProperty("max_dangle_deg", std::to_string(w.angle_deg));
}

// The OpenDSS file's L81 (175 ft) against the IEEE table's 475 ft: the published voltages
// downstream of node 80 are matched by 475 ft (SOURCE.md notes the discrepancy).
TEST(Ieee123Published, IeeeLengthOfL81FitsThePublishedVoltagesBetterThanOpenDssLength) {
  std::vector<Published> downstream;
  for (const Published& p : published_voltages())
    if (p.node == "81" || p.node == "82" || p.node == "83" || p.node == "84" || p.node == "85")
      downstream.push_back(p);
  ASSERT_EQ(downstream.size(), 11u);
  const Worst ieee = compare(run("IEEE123Master_IEEElengths.dss"), downstream, 0.002, 0.2);
  const Worst opendss = compare(run("IEEE123Master.dss"), downstream, 0.002, 0.2);
  std::cout << "nodes 81-85: L81 = 475 ft max |dV| " << ieee.v_pu << " pu, " << ieee.angle_deg
            << " deg; L81 = 175 ft " << opendss.v_pu << " pu, " << opendss.angle_deg << " deg\n";
  EXPECT_LT(ieee.v_pu, opendss.v_pu / 2.0);
  EXPECT_LT(ieee.angle_deg, opendss.angle_deg / 2.0);
}

// Issue 3, performance: "well under a second". 0.25 s leaves two orders of magnitude over the
// few milliseconds measured, for a loaded 2-core CI machine.
TEST(Ieee123Published, PowerFlowTakesWellUnderASecond) {
  const network::Network n = [] {
    network::Network net = network::read_opendss(kSource / "configs" / "ieee123" / "IEEE123Master_IEEElengths.dss");
    network::set_regulator_taps(net, published_taps());
    return net;
  }();
  const PowerFlowResult r = solve(n);
  std::cout << "IEEE 123 power flow: " << r.solve_seconds * 1e3 << " ms, " << r.iterations << " iterations\n";
  EXPECT_LT(r.solve_seconds, 0.25);
}

}  // namespace
}  // namespace nmg::powerflow
