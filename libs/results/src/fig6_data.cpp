#include "nmg/results/fig6_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nmg/results/number_text.h"

namespace nmg::results {

namespace {

std::vector<std::size_t> column_indices(const Table& plant, const std::vector<std::string>& columns) {
  std::vector<std::size_t> out;
  for (const std::string& c : columns) {
    const auto index = plant.column(c);
    if (!index) throw std::invalid_argument(plant.source() + " has no column " + c);
    out.push_back(*index);
  }
  return out;
}

void write_row(std::ostream& out, double time_s, const std::vector<double>& values) {
  std::string line = time_text(time_s);
  for (double v : values) line += "," + round_trip_number(v);
  out << line << '\n';
}

// Rows [begin, end) as two rows: the minima at the first time, the maxima at
// the last. fmin/fmax skip a nan (a gap stays a gap only where all are nan).
void write_envelope(std::ostream& out, const Table& plant, const std::vector<std::size_t>& cols, std::size_t begin,
                    std::size_t end) {
  std::vector<double> lo(cols.size(), NAN), hi(cols.size(), NAN);
  for (std::size_t r = begin; r < end; ++r) {
    for (std::size_t c = 0; c < cols.size(); ++c) {
      const double v = plant.at(r, cols[c]);
      lo[c] = std::fmin(lo[c], v);
      hi[c] = std::fmax(hi[c], v);
    }
  }
  write_row(out, plant.time_s(begin), lo);
  write_row(out, plant.time_s(end - 1), hi);
}

}  // namespace

std::vector<std::string> fig6_columns(const Fig6Plot& plot) {
  std::vector<std::string> out;
  for (std::size_t panel = 0; panel < kQuantities.size(); ++panel) {
    for (const auto& line : plot.ibrs) {
      const auto& ch = line.channels[panel];
      if (ch && std::find(out.begin(), out.end(), ch->column) == out.end()) out.push_back(ch->column);
    }
  }
  return out;
}

void write_fig6_data(std::ostream& out, const Table& plant, const std::vector<std::string>& columns,
                     std::size_t max_rows) {
  if (max_rows < 2) throw std::invalid_argument("fig6.csv needs room for two rows at least");
  const std::vector<std::size_t> cols = column_indices(plant, columns);
  std::string header = "time_s";
  for (const std::string& c : columns) header += "," + c;
  out << header << '\n';
  const std::size_t rows = plant.row_count();
  if (rows <= max_rows) {
    std::vector<double> values(cols.size());
    for (std::size_t r = 0; r < rows; ++r) {
      for (std::size_t c = 0; c < cols.size(); ++c) values[c] = plant.at(r, cols[c]);
      write_row(out, plant.time_s(r), values);
    }
    return;
  }
  const std::size_t buckets = max_rows / 2;
  for (std::size_t b = 0; b < buckets; ++b) write_envelope(out, plant, cols, b * rows / buckets, (b + 1) * rows / buckets);
}

}  // namespace nmg::results
