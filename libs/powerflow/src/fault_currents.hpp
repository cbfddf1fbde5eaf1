// The fault equations at one bus, in phase coordinates: given the Thevenin equivalent over the
// faulted phases, the currents that flow into a fault joining them.
#pragma once

#include <Eigen/Dense>

namespace nmg::powerflow::detail {

// Each faulted phase p reaches a common fault point x through r_fault_ohm:
//   V_p = V_open,p - sum_q Z_pq I_q       (Thevenin, only faulted phases inject)
//   V_p - r_fault_ohm I_p = V_x
// with V_x = 0 for a fault to ground, else sum_p I_p = 0 (x floats). Returns I per phase, from
// the network into the fault. Throws std::runtime_error when the equations are singular (a
// fault across phases that the network ties together with no impedance).
Eigen::VectorXcd fault_currents(const Eigen::MatrixXcd& z_ohm, const Eigen::VectorXcd& v_open_volt, bool to_ground,
                                double r_fault_ohm);

}  // namespace nmg::powerflow::detail
