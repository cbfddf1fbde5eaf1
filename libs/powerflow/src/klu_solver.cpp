#include "klu_solver.hpp"

#include <stdexcept>
#include <string>

namespace nmg::powerflow::detail {

KluComplex::KluComplex(int n, std::vector<int> col_start, std::vector<int> row_index,
                       std::vector<std::complex<double>> values, double min_rcond)
    : col_start_(std::move(col_start)),
      row_index_(std::move(row_index)),
      values_(std::move(values)),
      klu_(n, col_start_.data(), row_index_.data()) {
  if (!klu_.analyzed()) throw std::runtime_error("KLU analysis failed, status " + std::to_string(klu_.status()));
  const sparse::FactorOutcome outcome = klu_.factor(col_start_.data(), row_index_.data(), values_.data(), min_rcond);
  rcond_ = klu_.rcond();
  if (outcome == sparse::FactorOutcome::singular || outcome == sparse::FactorOutcome::failed) {
    throw std::runtime_error("nodal matrix is singular (a node with no path to ground or source?), KLU status " +
                             std::to_string(klu_.status()));
  }
  if (outcome == sparse::FactorOutcome::ill_conditioned)
    throw std::runtime_error("nodal matrix is ill-conditioned: KLU rcond " + std::to_string(rcond_));
}

KluComplex::KluComplex(const Eigen::SparseMatrix<std::complex<double>>& a, double min_rcond)
    : KluComplex(static_cast<int>(a.rows()), std::vector<int>(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1),
                 std::vector<int>(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros()),
                 std::vector<std::complex<double>>(a.valuePtr(), a.valuePtr() + a.nonZeros()), min_rcond) {}

KluComplex::~KluComplex() = default;

void KluComplex::solve(std::vector<std::complex<double>>& b) {
  if (!klu_.solve_in_place(b.data()))
    throw std::runtime_error("KLU solve failed, status " + std::to_string(klu_.status()));
}

}  // namespace nmg::powerflow::detail
