#pragma once
// Windows of rows in simulated time, and the maximum a metric takes over
// one: a NaN anywhere makes the maximum NaN (a blown-up run must not look
// calm because std::max skipped its NaNs).
#include <cstddef>
#include <optional>

#include "nmg/results/table.h"

namespace nmg::results {

struct RowRange {
  std::size_t begin = 0, end = 0;  // [begin, end)
  bool empty() const { return begin >= end; }
};

// Rows with time_s >= t_from_s (within 1 ns: times are printed in us).
RowRange rows_from(const Table& t, double t_from_s);
// The last `window_s` seconds of the table: rows with time_s >= t_last - window_s.
RowRange final_rows(const Table& t, double window_s);

class MaxTracker {
 public:
  void add(double v);
  std::optional<double> result() const;  // nullopt if nothing was added

 private:
  bool any_ = false;
  bool nan_ = false;
  double max_ = 0;
};

}  // namespace nmg::results
