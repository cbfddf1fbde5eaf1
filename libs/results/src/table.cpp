#include "nmg/results/table.h"

#include <stdexcept>

namespace nmg::results {

namespace {

std::vector<double> flattened(const std::vector<std::vector<double>>& rows, std::size_t width,
                              const std::string& source) {
  std::vector<double> values;
  values.reserve(rows.size() * width);
  for (const auto& row : rows) {
    if (row.size() != width) throw std::invalid_argument(source + ": row length differs from header");
    values.insert(values.end(), row.begin(), row.end());
  }
  return values;
}

}  // namespace

Table::Table(std::string source, std::vector<std::string> columns, const std::vector<std::vector<double>>& rows)
    : source_(std::move(source)), columns_(std::move(columns)) {
  values_ = flattened(rows, columns_.size(), source_);
  index_and_check();
}

Table Table::row_major(std::string source, std::vector<std::string> columns, std::vector<double> values) {
  Table t;
  t.source_ = std::move(source);
  t.columns_ = std::move(columns);
  t.values_ = std::move(values);
  t.index_and_check();
  return t;
}

void Table::index_and_check() {
  if (!columns_.empty() && (columns_.size() < 2 || columns_[0] != "tick" || columns_[1] != "time_s"))
    throw std::invalid_argument(source_ + ": a time series starts with tick,time_s");
  if (columns_.empty() ? !values_.empty() : values_.size() % columns_.size() != 0)
    throw std::invalid_argument(source_ + ": row length differs from header");
  for (std::size_t c = 0; c < columns_.size(); ++c) column_index_.emplace(columns_[c], c);
  for (std::size_t r = 1; r < row_count(); ++r) {
    if (at(r, 0) <= at(r - 1, 0)) throw std::invalid_argument(source_ + ": ticks do not increase");
  }
}

std::optional<std::size_t> Table::column(std::string_view name) const {
  const auto it = column_index_.find(std::string(name));
  if (it == column_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> Table::row_of_tick(Tick k) const {
  // Ticks increase: a binary search over column 0.
  std::size_t lo = 0, hi = row_count();
  while (lo < hi) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (tick(mid) < k) lo = mid + 1;
    else hi = mid;
  }
  if (lo < row_count() && tick(lo) == k) return lo;
  return std::nullopt;
}

}  // namespace nmg::results
