#include "nmg/results/row_window.h"

#include <cmath>
#include <limits>

namespace nmg::results {

RowRange rows_from(const Table& t, double t_from_s) {
  constexpr double kTimeTolerance_s = 1e-9;
  std::size_t r = 0;
  while (r < t.row_count() && t.time_s(r) < t_from_s - kTimeTolerance_s) ++r;
  return {r, t.row_count()};
}

RowRange final_rows(const Table& t, double window_s) {
  if (t.row_count() == 0) return {};
  return rows_from(t, t.time_s(t.row_count() - 1) - window_s);
}

void MaxTracker::add(double v) {
  if (std::isnan(v)) nan_ = true;
  if (!any_ || v > max_) max_ = v;
  any_ = true;
}

std::optional<double> MaxTracker::result() const {
  if (!any_) return std::nullopt;
  return nan_ ? std::numeric_limits<double>::quiet_NaN() : max_;
}

}  // namespace nmg::results
