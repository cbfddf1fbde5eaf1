#pragma once
// The EMT's face of the shared KLU wrapper (nmg/sparse/klu_factors.hpp, which owns the
// condition-check and refactor-fallback policy) over a SparseSystem: analyze once, factor
// once, refactor numerically on a topology change, solve in place (with the factors copied out
// into a solve specialised to their fixed pattern). A failed check throws
// (errors.hpp): a zero pivot, naming the column, or a reciprocal condition estimate below
// the threshold.

#include <cstddef>
#include <memory>
#include <span>

#include "nmg/emt/sparse_system.hpp"

namespace nmg::sparse {
enum class FactorOutcome;
}  // namespace nmg::sparse

namespace nmg::emt {

class KluSolver {
 public:
  /// min_rcond: threshold on klu_rcond = min|U_kk| / max|U_kk| (after KLU's scaling).
  KluSolver(SparseSystem& system, double min_rcond);
  ~KluSolver();
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;

  /// klu_factor: new pivot order (allocates the numeric factors), then the checks.
  void factor();
  /// klu_refactor (same pivot order, no allocation); if a pivot vanished or klu_rcond
  /// fell below fresh_below_rcond, factor() afresh instead. Returns true if it did.
  bool refactor(double fresh_below_rcond = 0.0);
  /// Solves A x = b in place on rhs (size n) with the factors copied out of KLU after the last
  /// (re)factorization (nmg/sparse/fixed_pattern_lu.hpp): klu_solve's arithmetic, bit-identical
  /// result, without its generic parts. No allocation.
  void solve_in_place(std::span<double> rhs);
  /// The same with klu_solve itself: the reference for tests and benchmarks.
  void klu_solve_in_place(std::span<double> rhs);
  /// klu_condest of the current factors: 1-norm condition estimate (costs a few solves).
  double condition_estimate();
  double rcond() const { return rcond_; }
  /// Entries of the current factors: KLU's lnz + unz + nzoff (L and U each with the diagonal,
  /// F the off-diagonal blocks), what the solve reads. 0 before the first factorization.
  std::size_t factor_nonzeros() const;

  /// Column KLU found singular, or -1. Set before SingularMatrixError is thrown.
  int singular_column() const { return singular_col_; }

 private:
  void check(sparse::FactorOutcome outcome, const char* what);

  SparseSystem& system_;
  double min_rcond_;
  struct Klu;  // sparse::KluFactors<double>, kept out of this header
  std::unique_ptr<Klu> klu_;
  double rcond_ = 0.0;
  int singular_col_ = -1;
};

}  // namespace nmg::emt
