// Sequence values to phase matrices: Zs = (2 Z1 + Z0) / 3 on the diagonal, Zm = (Z0 - Z1) / 3 off it.
#include "dss_specs.hpp"

namespace nmg::network::detail {
namespace {

Eigen::MatrixXd from_sequence(int n, double v1, double v0) {
  if (n == 1) return Eigen::MatrixXd::Constant(1, 1, (2.0 * v1 + v0) / 3.0);
  Eigen::MatrixXd m = Eigen::MatrixXd::Constant(n, n, (v0 - v1) / 3.0);
  m.diagonal().setConstant((2.0 * v1 + v0) / 3.0);
  return m;
}

}  // namespace

void ImpedanceSpec::to_matrix_mode() {
  if (matrix_mode) return;
  r = from_sequence(nphases, r1, r0);
  x = from_sequence(nphases, x1, x0);
  c = from_sequence(nphases, c1, c0);
  matrix_mode = true;
}

Eigen::MatrixXd ImpedanceSpec::r_matrix() const { return matrix_mode ? r : from_sequence(nphases, r1, r0); }
Eigen::MatrixXd ImpedanceSpec::x_matrix() const { return matrix_mode ? x : from_sequence(nphases, x1, x0); }
Eigen::MatrixXd ImpedanceSpec::c_matrix_nf() const { return matrix_mode ? c : from_sequence(nphases, c1, c0); }

}  // namespace nmg::network::detail
