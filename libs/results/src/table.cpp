#include "nmg/results/table.h"

#include <stdexcept>

namespace nmg::results {

Table::Table(std::string source, std::vector<std::string> columns, std::vector<std::vector<double>> rows)
    : source_(std::move(source)), columns_(std::move(columns)), rows_(std::move(rows)) {
  if (!columns_.empty() && (columns_.size() < 2 || columns_[0] != "tick" || columns_[1] != "time_s"))
    throw std::invalid_argument(source_ + ": a time series starts with tick,time_s");
  for (std::size_t c = 0; c < columns_.size(); ++c) column_index_.emplace(columns_[c], c);
  for (std::size_t r = 0; r < rows_.size(); ++r) {
    if (rows_[r].size() != columns_.size()) throw std::invalid_argument(source_ + ": row length differs from header");
    tick_rows_.emplace(tick(r), r);
  }
}

std::optional<std::size_t> Table::column(std::string_view name) const {
  const auto it = column_index_.find(std::string(name));
  if (it == column_index_.end()) return std::nullopt;
  return it->second;
}

std::optional<std::size_t> Table::row_of_tick(Tick k) const {
  const auto it = tick_rows_.find(k);
  if (it == tick_rows_.end()) return std::nullopt;
  return it->second;
}

}  // namespace nmg::results
