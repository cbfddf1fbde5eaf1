#include "nmg/powerflow/voltage_csv.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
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

// V_12, V_23, V_31 of a balanced set are sqrt(3) times the phase voltage, leading by 30 degrees;
// a bus with phases 2 and 3 only has V_23; a single-phase bus has none.
TEST(VoltageCsv, LineToLineWritesEachPhasePairInPuOfTheLineToLineBase) {
  PowerFlowResult r;
  const double base = 2400.0;
  auto phase = [&](double deg) { return std::polar(base, deg * std::numbers::pi / 180.0); };
  r.voltages.push_back({"799", 1, phase(0.0), base, true});
  r.voltages.push_back({"799", 2, phase(-120.0), base, true});
  r.voltages.push_back({"799", 3, phase(120.0), base, true});
  r.voltages.push_back({"645", 2, phase(-120.0), base, true});
  r.voltages.push_back({"645", 3, 0.5 * phase(120.0), base, true});
  r.voltages.push_back({"611", 3, phase(120.0), base, true});
  std::ostringstream out;
  write_line_to_line_csv(r, out);
  const double v23 = std::abs(phase(-120.0) - 0.5 * phase(120.0)) / (base * std::sqrt(3.0));
  const double a23 = std::arg(phase(-120.0) - 0.5 * phase(120.0)) * 180.0 / std::numbers::pi;
  char row[64];
  std::snprintf(row, sizeof row, "645,2-3,%.7f,%.5f\n", v23, a23);
  EXPECT_EQ(out.str(),
            "bus,phases,v_pu,angle_deg\n"
            "799,1-2,1.0000000,30.00000\n"
            "799,2-3,1.0000000,-90.00000\n"
            "799,3-1,1.0000000,150.00000\n" +
                std::string(row));
}

}  // namespace
}  // namespace nmg::powerflow
