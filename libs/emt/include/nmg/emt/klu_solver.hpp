#pragma once
// Thin owner of the KLU objects: analyze once, factor once, refactor numerically on a
// topology change, solve in place. Every factorization is checked: a zero pivot or a
// reciprocal condition estimate below the threshold throws, naming the column.

#include <memory>
#include <span>

#include "nmg/emt/sparse_system.hpp"

namespace nmg::emt {

class KluSolver {
 public:
  /// min_rcond: threshold on klu_rcond = min|U_kk| / max|U_kk| (after KLU's scaling).
  KluSolver(SparseSystem& system, double min_rcond);
  ~KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  /// klu_factor (first time) or klu_refactor (same pivots, no allocation), then checks.
  void factor();
  void refactor();
  /// Solves A x = b in place on rhs (size n). No allocation.
  void solve_in_place(std::span<double> rhs);
  /// klu_condest of the current factors: 1-norm condition estimate (costs a few solves).
  double condition_estimate();
  double rcond() const { return rcond_; }

  /// Column KLU found singular, or -1. Set before SingularMatrixError is thrown.
  int singular_column() const { return singular_col_; }

 private:
  void check(const char* what);

  SparseSystem& system_;
  double min_rcond_;
  struct Klu;  // the KLU objects, kept out of this header
  std::unique_ptr<Klu> klu_;
  double rcond_ = 0.0;
  int singular_col_ = -1;
};

}  // namespace nmg::emt
