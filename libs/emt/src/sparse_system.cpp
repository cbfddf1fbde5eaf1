#include "nmg/emt/sparse_system.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace nmg::emt {

SparseSystem::SparseSystem(int unknowns, std::vector<MatrixPosition> positions, std::vector<double> values)
    : n_(unknowns), positions_(std::move(positions)), contributions_(std::move(values)) {
  if (positions_.size() != contributions_.size()) throw std::logic_error("SparseSystem: positions and values differ");
  for (const MatrixPosition& p : positions_) {
    if (p.row < 0 || p.row >= n_ || p.col < 0 || p.col >= n_) throw std::out_of_range("SparseSystem: stamp outside the matrix");
  }
  // Contributions in column-major order; ties keep the stamping order, which fixes the
  // summation order of every entry for the life of the run.
  std::vector<std::size_t> order(positions_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [this](std::size_t a, std::size_t b) {
    const MatrixPosition& pa = positions_[a];
    const MatrixPosition& pb = positions_[b];
    return pa.col != pb.col ? pa.col < pb.col : pa.row < pb.row;
  });

  col_ptr_.assign(static_cast<std::size_t>(n_) + 1, 0);
  entry_of_contribution_.resize(positions_.size());
  source_ptr_.push_back(0);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const MatrixPosition& p = positions_[order[k]];
    const bool new_entry = k == 0 || !(positions_[order[k - 1]] == p);
    if (new_entry) {
      if (k != 0) source_ptr_.push_back(sources_.size());
      row_idx_.push_back(p.row);
      ++col_ptr_[static_cast<std::size_t>(p.col) + 1];
    }
    entry_of_contribution_[order[k]] = row_idx_.size() - 1;
    sources_.push_back(order[k]);
  }
  source_ptr_.push_back(sources_.size());
  std::partial_sum(col_ptr_.begin(), col_ptr_.end(), col_ptr_.begin());
  csc_values_.assign(row_idx_.size(), 0.0);
  refresh(0, positions_.size());
}

std::span<const MatrixPosition> SparseSystem::positions(std::size_t begin, std::size_t end) const {
  return std::span<const MatrixPosition>(positions_).subspan(begin, end - begin);
}

std::span<double> SparseSystem::contributions(std::size_t begin, std::size_t end) {
  return std::span<double>(contributions_).subspan(begin, end - begin);
}

void SparseSystem::refresh(std::size_t begin, std::size_t end) {
  for (std::size_t c = begin; c < end; ++c) {
    const std::size_t e = entry_of_contribution_[c];
    double sum = 0.0;
    for (std::size_t s = source_ptr_[e]; s < source_ptr_[e + 1]; ++s) sum += contributions_[sources_[s]];
    csc_values_[e] = sum;
  }
}

std::vector<double> SparseSystem::dense() const {
  const auto n = static_cast<std::size_t>(n_);
  std::vector<double> a(n * n, 0.0);
  for (std::size_t col = 0; col < n; ++col) {
    for (auto e = static_cast<std::size_t>(col_ptr_[col]); e < static_cast<std::size_t>(col_ptr_[col + 1]); ++e) {
      a[static_cast<std::size_t>(row_idx_[e]) * n + col] = csc_values_[e];
    }
  }
  return a;
}

}  // namespace nmg::emt
