// Line-to-line voltages from a power-flow result: for every bus, each pair of its phases 1-2,
// 2-3, 3-1 that both exist, in pu of the bus's nominal line-to-line voltage. IEEE 37's results
// are published this way (V_AB, V_BC, V_CA).
#pragma once

#include "nmg/powerflow/powerflow.hpp"

#include <complex>
#include <string>
#include <vector>

namespace nmg::powerflow {

struct LineToLineVoltage {
  std::string bus;
  int from_node = 0;             // V = V(from_node) - V(to_node)
  int to_node = 0;
  std::complex<double> v_volt;
  double base_ll_volt = 0.0;     // the bus's nominal line-to-line voltage
  bool energized = true;
  double magnitude_pu() const;
  double angle_deg() const;
};

// In the result's bus order; pairs in the order 1-2, 2-3, 3-1.
std::vector<LineToLineVoltage> line_to_line_voltages(const PowerFlowResult& result);

}  // namespace nmg::powerflow
