#pragma once
// The one owner of SuiteSparse KLU objects (32-bit indices: klu_* for real matrices, klu_z_*
// for complex ones) over a square matrix in compressed columns. The caller keeps the arrays;
// every call takes them. Analysis once (constructor), then factor / refactor / solve.
//
// One condition-check policy for every factorization, reported as a FactorOutcome (the
// callers turn it into their own exceptions):
//   singular         KLU found a zero pivot (halt_if_singular is set), or gave no factors;
//   failed           any other KLU status (out of memory, invalid input);
//   ill_conditioned  klu_rcond (smallest over largest |U_kk|) below min_rcond, or NaN.
// A refactorization keeps the pivot order of the last klu_factor; if the values changed so
// much that a pivot vanished or rcond fell below fresh_below_rcond, it factors afresh.

#include <klu.h>

#include <complex>
#include <type_traits>

namespace nmg::sparse {

enum class FactorOutcome { ok, singular, failed, ill_conditioned };

template <class Scalar>
class KluFactors {
  static_assert(std::is_same_v<Scalar, double> || std::is_same_v<Scalar, std::complex<double>>,
                "KLU factors real (double) or complex (std::complex<double>) matrices");
  static constexpr bool kComplex = std::is_same_v<Scalar, std::complex<double>>;

 public:
  /// klu_defaults, halt_if_singular, klu_analyze. On failure analyzed() is false and status() says why.
  KluFactors(int n, int* col_ptr, int* row_idx);
  ~KluFactors();
  KluFactors(const KluFactors&) = delete;
  KluFactors& operator=(const KluFactors&) = delete;

  bool analyzed() const { return symbolic_ != nullptr; }
  bool factored() const { return numeric_ != nullptr; }
  /// The last KLU status (KLU_OK, KLU_SINGULAR, ...).
  int status() const { return common_.status; }

  /// klu_factor afresh (new pivot order; allocates the numeric factors), then the checks.
  FactorOutcome factor(int* col_ptr, int* row_idx, Scalar* values, double min_rcond);

  struct Refactored {
    FactorOutcome outcome;
    bool fresh;  // it called factor() (no factors yet, a vanished pivot or rcond < fresh_below_rcond)
  };
  /// klu_refactor (same pivot order, no allocation), falling back to factor() as described above.
  Refactored refactor(int* col_ptr, int* row_idx, Scalar* values, double min_rcond,
                      double fresh_below_rcond);

  /// Solves A x = b in place on rhs (n values). No allocation. False if KLU reports an error.
  bool solve_in_place(Scalar* rhs) {
    if constexpr (kComplex) {
      return klu_z_solve(symbolic_, numeric_, n_, 1, as_doubles(rhs), &common_) == 1;
    } else {
      return klu_solve(symbolic_, numeric_, n_, 1, rhs, &common_) == 1;
    }
  }

  /// klu_condest of the current factors: 1-norm condition estimate (costs a few solves).
  double condition_estimate(int* col_ptr, Scalar* values);
  /// klu_rcond of the last checked factorization.
  double rcond() const { return rcond_; }
  /// Column KLU found singular at the last factor(), or -1.
  int singular_column() const { return singular_col_; }

  /// The KLU objects, for klu_extract (fixed_pattern_lu.hpp); null before analysis / factorization.
  klu_symbolic* symbolic() { return symbolic_; }
  klu_numeric* numeric() { return numeric_; }
  klu_common* common() { return &common_; }

 private:
  // std::complex<double> is layout-compatible with double[2] ([complex.numbers]), which is what klu_z_* expect.
  static double* as_doubles(Scalar* p) { return reinterpret_cast<double*>(p); }
  void free_numeric();
  void update_rcond();
  FactorOutcome check_status();
  FactorOutcome check_rcond(double min_rcond) const;

  int n_;
  klu_common common_{};
  klu_symbolic* symbolic_ = nullptr;
  klu_numeric* numeric_ = nullptr;
  double rcond_ = 0.0;
  int singular_col_ = -1;
};

extern template class KluFactors<double>;
extern template class KluFactors<std::complex<double>>;

}  // namespace nmg::sparse
