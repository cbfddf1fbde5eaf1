#include "nmg/sparse/klu_factors.hpp"

namespace nmg::sparse {

template <class Scalar>
KluFactors<Scalar>::KluFactors(int n, int* col_ptr, int* row_idx) : n_(n) {
  klu_defaults(&common_);
  common_.halt_if_singular = 1;
  symbolic_ = klu_analyze(n_, col_ptr, row_idx, &common_);
}

template <class Scalar>
KluFactors<Scalar>::~KluFactors() {
  free_numeric();
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
}

template <class Scalar>
void KluFactors<Scalar>::free_numeric() {
  if (numeric_ == nullptr) return;
  if constexpr (kComplex) {
    klu_z_free_numeric(&numeric_, &common_);
  } else {
    klu_free_numeric(&numeric_, &common_);
  }
}

template <class Scalar>
void KluFactors<Scalar>::update_rcond() {
  if constexpr (kComplex) {
    klu_z_rcond(symbolic_, numeric_, &common_);
  } else {
    klu_rcond(symbolic_, numeric_, &common_);
  }
  rcond_ = common_.rcond;
}

template <class Scalar>
FactorOutcome KluFactors<Scalar>::factor(int* col_ptr, int* row_idx, Scalar* values,
                                         double min_rcond) {
  free_numeric();
  if constexpr (kComplex) {
    numeric_ = klu_z_factor(col_ptr, row_idx, as_doubles(values), symbolic_, &common_);
  } else {
    numeric_ = klu_factor(col_ptr, row_idx, values, symbolic_, &common_);
  }
  if (const FactorOutcome s = check_status(); s != FactorOutcome::ok) return s;
  update_rcond();
  return check_rcond(min_rcond);
}

template <class Scalar>
typename KluFactors<Scalar>::Refactored KluFactors<Scalar>::refactor(int* col_ptr, int* row_idx,
                                                                     Scalar* values, double min_rcond,
                                                                     double fresh_below_rcond) {
  if (numeric_ == nullptr) return {factor(col_ptr, row_idx, values, min_rcond), true};
  int ok = 0;
  if constexpr (kComplex) {
    ok = klu_z_refactor(col_ptr, row_idx, as_doubles(values), symbolic_, numeric_, &common_);
  } else {
    ok = klu_refactor(col_ptr, row_idx, values, symbolic_, numeric_, &common_);
  }
  if (ok != 0 && common_.status == KLU_OK) {
    update_rcond();
    // Written so that a NaN rcond goes on to the fresh factorization and its checks.
    if (rcond_ >= fresh_below_rcond) return {check_rcond(min_rcond), false};
  }
  return {factor(col_ptr, row_idx, values, min_rcond), true};
}

template <class Scalar>
FactorOutcome KluFactors<Scalar>::check_status() {
  singular_col_ = -1;
  if (common_.status == KLU_SINGULAR || (numeric_ == nullptr && common_.status == KLU_OK)) {
    singular_col_ = common_.singular_col;
    return FactorOutcome::singular;
  }
  if (common_.status != KLU_OK || numeric_ == nullptr) return FactorOutcome::failed;
  return FactorOutcome::ok;
}

template <class Scalar>
FactorOutcome KluFactors<Scalar>::check_rcond(double min_rcond) const {
  // Written so that a NaN rcond (a NaN in the matrix) also fails.
  return rcond_ >= min_rcond ? FactorOutcome::ok : FactorOutcome::ill_conditioned;
}

template <class Scalar>
double KluFactors<Scalar>::condition_estimate(int* col_ptr, Scalar* values) {
  if constexpr (kComplex) {
    klu_z_condest(col_ptr, as_doubles(values), symbolic_, numeric_, &common_);
  } else {
    klu_condest(col_ptr, values, symbolic_, numeric_, &common_);
  }
  return common_.condest;
}

template class KluFactors<double>;
template class KluFactors<std::complex<double>>;

}  // namespace nmg::sparse
