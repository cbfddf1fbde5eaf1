#include "nmg/powerflow/voltage_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>

namespace nmg::powerflow {
namespace {

TEST(VoltageCsv, WritesBusPhasePerUnitAndDegreesPerNode) {
  PowerFlowResult r;
  const double base = 2400.0;
  r.voltages.push_back({"650", 1, std::polar(1.01 * base, -30.0 * std::numbers::pi / 180.0), base, true});
  r.voltages.push_back({"off", 3, {}, base, false});
  std::ostringstream out;
  write_voltage_csv(r, out);
  EXPECT_EQ(out.str(),
            "bus,phase,v_pu,angle_deg\n"
            "650,1,1.0100000,-30.00000\n"
            "off,3,0.0000000,0.00000\n");
}

}  // namespace
}  // namespace nmg::powerflow
