#include "klu_solver.hpp"

#include <stdexcept>
#include <string>

namespace nmg::powerflow::detail {
namespace {
// std::complex<double> is layout-compatible with double[2] ([complex.numbers]), which is what klu_z_* expect.
double* as_doubles(std::complex<double>* p) { return reinterpret_cast<double*>(p); }
}  // namespace

KluComplex::KluComplex(int n, std::vector<int> col_start, std::vector<int> row_index,
                       std::vector<std::complex<double>> values, double min_rcond)
    : n_(n), col_start_(std::move(col_start)), row_index_(std::move(row_index)), values_(std::move(values)) {
  klu_defaults(&common_);
  symbolic_ = klu_analyze(n_, col_start_.data(), row_index_.data(), &common_);
  if (symbolic_ == nullptr) throw std::runtime_error("KLU analysis failed, status " + std::to_string(common_.status));
  numeric_ = klu_z_factor(col_start_.data(), row_index_.data(), as_doubles(values_.data()), symbolic_, &common_);
  if (numeric_ == nullptr || common_.status == KLU_SINGULAR) {
    const int status = common_.status;
    release();
    throw std::runtime_error("nodal matrix is singular (a node with no path to ground or source?), KLU status " +
                             std::to_string(status));
  }
  klu_z_rcond(symbolic_, numeric_, &common_);
  rcond_ = common_.rcond;
  if (!(rcond_ >= min_rcond)) {
    release();
    throw std::runtime_error("nodal matrix is ill-conditioned: KLU rcond " + std::to_string(rcond_));
  }
}

KluComplex::KluComplex(const Eigen::SparseMatrix<std::complex<double>>& a, double min_rcond)
    : KluComplex(static_cast<int>(a.rows()), std::vector<int>(a.outerIndexPtr(), a.outerIndexPtr() + a.cols() + 1),
                 std::vector<int>(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros()),
                 std::vector<std::complex<double>>(a.valuePtr(), a.valuePtr() + a.nonZeros()), min_rcond) {}

KluComplex::~KluComplex() { release(); }

void KluComplex::release() {
  if (numeric_ != nullptr) klu_z_free_numeric(&numeric_, &common_);
  if (symbolic_ != nullptr) klu_free_symbolic(&symbolic_, &common_);
  numeric_ = nullptr;
  symbolic_ = nullptr;
}

void KluComplex::solve(std::vector<std::complex<double>>& b) {
  if (klu_z_solve(symbolic_, numeric_, n_, 1, as_doubles(b.data()), &common_) != 1)
    throw std::runtime_error("KLU solve failed, status " + std::to_string(common_.status));
}

}  // namespace nmg::powerflow::detail
