#include "nmg/emt/klu_solver.hpp"

#include <klu.h>

#include <cmath>
#include <string>

#include "nmg/emt/errors.hpp"

namespace nmg::emt {

struct KluSolver::Klu {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
};

KluSolver::KluSolver(SparseSystem& system, double min_rcond)
    : system_(system), min_rcond_(min_rcond), klu_(std::make_unique<Klu>()) {
  klu_defaults(&klu_->common);
  klu_->common.halt_if_singular = 1;
  klu_->symbolic = klu_analyze(system_.size(), system_.col_ptr_data(), system_.row_idx_data(), &klu_->common);
  if (klu_->symbolic == nullptr) {
    throw SingularMatrixError("klu_analyze failed (status " + std::to_string(klu_->common.status) +
                              "): the matrix is structurally singular");
  }
}

KluSolver::~KluSolver() {
  if (klu_->numeric != nullptr) klu_free_numeric(&klu_->numeric, &klu_->common);
  if (klu_->symbolic != nullptr) klu_free_symbolic(&klu_->symbolic, &klu_->common);
}

void KluSolver::factor() {
  if (klu_->numeric != nullptr) klu_free_numeric(&klu_->numeric, &klu_->common);
  klu_->numeric = klu_factor(system_.col_ptr_data(), system_.row_idx_data(), system_.values_data(), klu_->symbolic,
                             &klu_->common);
  check("klu_factor");
}

bool KluSolver::refactor(double fresh_below_rcond) {
  if (klu_->numeric == nullptr) {
    factor();
    return true;
  }
  const int ok = klu_refactor(system_.col_ptr_data(), system_.row_idx_data(), system_.values_data(), klu_->symbolic,
                              klu_->numeric, &klu_->common);
  if (ok != 0 && klu_->common.status == KLU_OK) {
    klu_rcond(klu_->symbolic, klu_->numeric, &klu_->common);
    rcond_ = klu_->common.rcond;
    // Written so that a NaN rcond goes on to the fresh factorization and its checks.
    if (rcond_ >= fresh_below_rcond) {
      check_rcond("klu_refactor");
      return false;
    }
  }
  factor();
  return true;
}

void KluSolver::check(const char* what) {
  check_status(what);
  klu_rcond(klu_->symbolic, klu_->numeric, &klu_->common);
  rcond_ = klu_->common.rcond;
  check_rcond(what);
}

void KluSolver::check_status(const char* what) {
  klu_common& c = klu_->common;
  singular_col_ = -1;
  if (c.status == KLU_SINGULAR || (klu_->numeric == nullptr && c.status == KLU_OK)) {
    singular_col_ = c.singular_col;
    throw SingularMatrixError(std::string(what) + ": zero pivot, the matrix is singular");
  }
  if (c.status != KLU_OK || klu_->numeric == nullptr) {
    throw SolverError(std::string(what) + " failed with KLU status " + std::to_string(c.status));
  }
}

void KluSolver::check_rcond(const char* what) {
  // Written so that a NaN rcond (a NaN in the matrix) also fails.
  if (!(rcond_ >= min_rcond_)) {
    throw IllConditionedMatrixError(std::string(what) + ": reciprocal condition estimate " + std::to_string(rcond_) +
                                    " below the threshold " + std::to_string(min_rcond_));
  }
}

void KluSolver::solve_in_place(std::span<double> rhs) {
  klu_solve(klu_->symbolic, klu_->numeric, system_.size(), 1, rhs.data(), &klu_->common);
}

double KluSolver::condition_estimate() {
  klu_condest(system_.col_ptr_data(), system_.values_data(), klu_->symbolic, klu_->numeric, &klu_->common);
  return klu_->common.condest;
}

}  // namespace nmg::emt
