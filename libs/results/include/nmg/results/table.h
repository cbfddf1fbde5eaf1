#pragma once
// One recorded time series (plant.csv, agent<i>.csv, relay<b>.csv): named
// columns of doubles, one row per recorded control tick, ticks strictly
// increasing. Column 0 is `tick`, column 1 `time_s`; a table without columns
// stands for a file the process never got to write a complete header into.
// The values are one row-major block: an hour's run is a few million rows,
// and a vector per row would double their memory.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "nmg/core/sim_time.h"

namespace nmg::results {

class Table {
 public:
  Table() = default;
  // columns empty, or starting with tick,time_s; every row as long as columns.
  Table(std::string source, std::vector<std::string> columns, const std::vector<std::vector<double>>& rows);
  // The same from one row-major block (values.size() a multiple of columns.size()).
  static Table row_major(std::string source, std::vector<std::string> columns, std::vector<double> values);

  const std::string& source() const { return source_; }  // the file it came from, for messages
  const std::vector<std::string>& columns() const { return columns_; }
  bool has_header() const { return !columns_.empty(); }
  std::size_t row_count() const { return columns_.empty() ? 0 : values_.size() / columns_.size(); }

  std::optional<std::size_t> column(std::string_view name) const;
  double at(std::size_t r, std::size_t c) const { return values_[r * columns_.size() + c]; }
  Tick tick(std::size_t r) const { return static_cast<Tick>(at(r, 0)); }
  double time_s(std::size_t r) const { return at(r, 1); }
  // The row recorded at control tick k, if any.
  std::optional<std::size_t> row_of_tick(Tick k) const;

 private:
  void index_and_check();

  std::string source_;
  std::vector<std::string> columns_;
  std::vector<double> values_;
  std::unordered_map<std::string, std::size_t> column_index_;
};

}  // namespace nmg::results
