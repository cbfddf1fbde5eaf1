#include "nmg/powerflow/fault_csv.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <sstream>

namespace nmg::powerflow {
namespace {

std::complex<double> polar_deg(double magnitude, double angle_deg) {
  return std::polar(magnitude, angle_deg * std::numbers::pi / 180.0);
}

TEST(FaultCsv, WritesOneRowPerFaultedPhaseAndThePositiveSequenceOfEachThreePhaseFault) {
  ShortCircuitResult r;
  r.faults.push_back({"13", FaultKind::three_phase, {1, 2, 3},
                      {polar_deg(1000.0, -80.0), polar_deg(1000.0, 160.0), polar_deg(1000.0, 40.0)}});
  r.faults.push_back({"13", FaultKind::line_to_line, {3, 1}, {polar_deg(866.0, 10.0), polar_deg(866.0, -170.0)}});
  r.faults.push_back({"11", FaultKind::line_to_ground, {1}, {polar_deg(512.25, -70.5)}});
  std::ostringstream out;
  write_fault_csv(r, out);
  EXPECT_EQ(out.str(),
            "bus,fault,phases,phase,i_a,angle_deg\n"
            "13,3ph,1.2.3,1,1000.0000,-80.00000\n"
            "13,3ph,1.2.3,2,1000.0000,160.00000\n"
            "13,3ph,1.2.3,3,1000.0000,40.00000\n"
            "13,3ph,1.2.3,pos,1000.0000,-80.00000\n"
            "13,ll,3.1,3,866.0000,10.00000\n"
            "13,ll,3.1,1,866.0000,-170.00000\n"
            "11,slg,1,1,512.2500,-70.50000\n");
}

TEST(FaultCsv, PositiveSequenceIsOnlyDefinedForThreePhaseFaults) {
  const BusFault slg{"11", FaultKind::line_to_ground, {1}, {1.0}};
  EXPECT_THROW(positive_sequence_a(slg), std::invalid_argument);
}

}  // namespace
}  // namespace nmg::powerflow
