#include "nmg/emt/klu_solver.hpp"

#include <string>

#include "nmg/emt/errors.hpp"
#include "nmg/sparse/fixed_pattern_lu.hpp"
#include "nmg/sparse/klu_factors.hpp"

namespace nmg::emt {

struct KluSolver::Klu : sparse::KluFactors<double> {
  using sparse::KluFactors<double>::KluFactors;
  sparse::FixedPatternLu fixed;  // the factors copied out after every (re)factorization
};

KluSolver::KluSolver(SparseSystem& system, double min_rcond)
    : system_(system),
      min_rcond_(min_rcond),
      klu_(std::make_unique<Klu>(system_.size(), system_.col_ptr_data(), system_.row_idx_data())) {
  if (!klu_->analyzed()) {
    throw SingularMatrixError("klu_analyze failed (status " + std::to_string(klu_->status()) +
                              "): the matrix is structurally singular");
  }
}

KluSolver::~KluSolver() = default;

void KluSolver::factor() {
  check(klu_->factor(system_.col_ptr_data(), system_.row_idx_data(), system_.values_data(), min_rcond_),
        "klu_factor");
}

bool KluSolver::refactor(double fresh_below_rcond) {
  const sparse::KluFactors<double>::Refactored r = klu_->refactor(
      system_.col_ptr_data(), system_.row_idx_data(), system_.values_data(), min_rcond_, fresh_below_rcond);
  check(r.outcome, r.fresh ? "klu_factor" : "klu_refactor");
  return r.fresh;
}

void KluSolver::check(sparse::FactorOutcome outcome, const char* what) {
  rcond_ = klu_->rcond();
  singular_col_ = klu_->singular_column();
  switch (outcome) {
    case sparse::FactorOutcome::ok:
      if (!klu_->fixed.load(klu_->symbolic(), klu_->numeric(), klu_->common()))
        throw SolverError(std::string("klu_extract after ") + what + " failed with KLU status " +
                          std::to_string(klu_->status()));
      return;
    case sparse::FactorOutcome::singular:
      throw SingularMatrixError(std::string(what) + ": zero pivot, the matrix is singular");
    case sparse::FactorOutcome::failed:
      throw SolverError(std::string(what) + " failed with KLU status " + std::to_string(klu_->status()));
    case sparse::FactorOutcome::ill_conditioned:
      throw IllConditionedMatrixError(std::string(what) + ": reciprocal condition estimate " +
                                      std::to_string(rcond_) + " below the threshold " + std::to_string(min_rcond_));
  }
}

void KluSolver::solve_in_place(std::span<double> rhs) { klu_->fixed.solve_in_place(rhs.data()); }

void KluSolver::klu_solve_in_place(std::span<double> rhs) { klu_->solve_in_place(rhs.data()); }

std::size_t KluSolver::factor_nonzeros() const {
  const klu_numeric* n = klu_->numeric();
  return n == nullptr ? 0 : static_cast<std::size_t>(n->lnz + n->unz + n->nzoff);
}

double KluSolver::condition_estimate() {
  return klu_->condition_estimate(system_.col_ptr_data(), system_.values_data());
}

}  // namespace nmg::emt
