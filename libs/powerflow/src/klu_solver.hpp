// Complex sparse LU of a square matrix given in compressed columns: the powerflow's face of the
// shared KLU wrapper (nmg/sparse/klu_factors.hpp, klu_z_*), which owns the condition checks.
#pragma once

#include <Eigen/SparseCore>

#include <complex>
#include <vector>

#include "nmg/sparse/klu_factors.hpp"

namespace nmg::powerflow::detail {

// Floor on KLU's cheap reciprocal condition estimate (smallest over largest pivot) for a nodal
// matrix. A floating node gives round-off pivots, about 1e-16 (machine epsilon); the IEEE 123
// matrix, with 1e-6 ohm switches beside lines of about 0.1 ohm, is at 4.5e-8. 1e-13 separates
// the two by 1000x each way.
constexpr double kNodalMinRcond = 1e-13;

class KluComplex {
 public:
  // Analyzes and factors. Throws std::runtime_error if the matrix is singular or its
  // reciprocal condition estimate is below `min_rcond`.
  KluComplex(int n, std::vector<int> col_start, std::vector<int> row_index,
             std::vector<std::complex<double>> values, double min_rcond);
  // The same from a compressed column-major Eigen matrix.
  KluComplex(const Eigen::SparseMatrix<std::complex<double>>& a, double min_rcond);
  ~KluComplex();
  KluComplex(const KluComplex&) = delete;
  KluComplex& operator=(const KluComplex&) = delete;

  // Solves A x = b in place.
  void solve(std::vector<std::complex<double>>& b);
  double rcond() const { return rcond_; }

 private:
  std::vector<int> col_start_, row_index_;
  std::vector<std::complex<double>> values_;
  sparse::KluFactors<std::complex<double>> klu_;
  double rcond_ = 0.0;
};

}  // namespace nmg::powerflow::detail
