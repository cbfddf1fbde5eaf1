// Complex sparse LU (SuiteSparse KLU, klu_z_*) of a square matrix given in compressed columns.
#pragma once

#include <klu.h>

#include <complex>
#include <vector>

namespace nmg::powerflow::detail {

class KluComplex {
 public:
  // Analyzes and factors. Throws std::runtime_error if the matrix is singular or its
  // reciprocal condition estimate is below `min_rcond`.
  KluComplex(int n, std::vector<int> col_start, std::vector<int> row_index,
             std::vector<std::complex<double>> values, double min_rcond);
  ~KluComplex();
  KluComplex(const KluComplex&) = delete;
  KluComplex& operator=(const KluComplex&) = delete;

  // Solves A x = b in place.
  void solve(std::vector<std::complex<double>>& b);
  double rcond() const { return rcond_; }

 private:
  void release();
  int n_;
  std::vector<int> col_start_, row_index_;
  std::vector<std::complex<double>> values_;
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  double rcond_ = 0.0;
};

}  // namespace nmg::powerflow::detail
