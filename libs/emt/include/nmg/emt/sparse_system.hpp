#pragma once
// The system matrix in compressed-column form, built once from the recorded stamp
// positions. Each CSC entry remembers which stamp contributions sum into it, so a
// component's restamp rewrites only its own contributions and re-sums only the entries
// it touches, in the original order: the values after any sequence of breaker events
// are bit-identical to a matrix built from scratch in that state.

#include <cstddef>
#include <span>
#include <vector>

#include "nmg/emt/stamp.hpp"

namespace nmg::emt {

class SparseSystem {
 public:
  SparseSystem() = default;
  SparseSystem(int unknowns, std::vector<MatrixPosition> positions, std::vector<double> values);

  int size() const { return n_; }
  std::size_t nonzeros() const { return row_idx_.size(); }
  std::span<const int> col_ptr() const { return col_ptr_; }
  std::span<const int> row_idx() const { return row_idx_; }
  std::span<const double> values() const { return csc_values_; }
  /// Mutable pointers for the C API of KLU, which does not modify them.
  int* col_ptr_data() { return col_ptr_.data(); }
  int* row_idx_data() { return row_idx_.data(); }
  double* values_data() { return csc_values_.data(); }

  std::span<const MatrixPosition> positions(std::size_t begin, std::size_t end) const;
  std::span<double> contributions(std::size_t begin, std::size_t end);
  /// Re-sums the CSC entries touched by contributions [begin, end).
  void refresh(std::size_t begin, std::size_t end);
  /// Dense copy (tests, small systems only).
  std::vector<double> dense() const;

 private:
  int n_ = 0;
  std::vector<MatrixPosition> positions_;
  std::vector<double> contributions_;
  std::vector<std::size_t> entry_of_contribution_;
  std::vector<int> col_ptr_, row_idx_;
  std::vector<double> csc_values_;
  // For each CSC entry e: contributions sources_[source_ptr_[e] .. source_ptr_[e+1]).
  std::vector<std::size_t> source_ptr_, sources_;
};

}  // namespace nmg::emt
