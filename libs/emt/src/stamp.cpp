#include "nmg/emt/stamp.hpp"

#include <stdexcept>
#include <string>

namespace nmg::emt {

MatrixStamper MatrixStamper::recording(std::vector<MatrixPosition>& positions, std::vector<double>& values) {
  MatrixStamper m;
  m.record_positions_ = &positions;
  m.record_values_ = &values;
  return m;
}

MatrixStamper MatrixStamper::overwriting(std::span<const MatrixPosition> positions, std::span<double> values) {
  MatrixStamper m;
  m.expected_positions_ = positions;
  m.overwrite_values_ = values;
  return m;
}

void MatrixStamper::add(UnknownIndex row, UnknownIndex col, double value) {
  if (row == kGround || col == kGround) return;
  if (record_positions_ != nullptr) {
    record_positions_->push_back({row, col});
    record_values_->push_back(value);
  } else {
    if (count_ >= expected_positions_.size() || !(expected_positions_[count_] == MatrixPosition{row, col})) {
      throw std::logic_error("restamp changed the sparse pattern at contribution " + std::to_string(count_));
    }
    overwrite_values_[count_] = value;
  }
  ++count_;
}

}  // namespace nmg::emt
