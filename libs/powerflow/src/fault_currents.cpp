#include "fault_currents.hpp"

#include <stdexcept>

namespace nmg::powerflow::detail {

Eigen::VectorXcd fault_currents(const Eigen::MatrixXcd& z_ohm, const Eigen::VectorXcd& v_open_volt, bool to_ground,
                                double r_fault_ohm) {
  const Eigen::Index n = z_ohm.rows();
  // Unknowns [I; V_x]: the floating fault point adds its voltage and Kirchhoff's current law.
  const Eigen::Index size = to_ground ? n : n + 1;
  Eigen::MatrixXcd a = Eigen::MatrixXcd::Zero(size, size);
  Eigen::VectorXcd b = Eigen::VectorXcd::Zero(size);
  a.topLeftCorner(n, n) = z_ohm + r_fault_ohm * Eigen::MatrixXcd::Identity(n, n);
  b.head(n) = v_open_volt;
  if (!to_ground) {
    a.block(0, n, n, 1).setOnes();
    a.block(n, 0, 1, n).setOnes();
  }
  const Eigen::FullPivLU<Eigen::MatrixXcd> lu(a);
  if (!lu.isInvertible()) throw std::runtime_error("the fault equations are singular");
  const Eigen::VectorXcd x = lu.solve(b);
  if (!x.allFinite()) throw std::runtime_error("the fault equations gave a non-finite current");
  return x.head(n);
}

}  // namespace nmg::powerflow::detail
