#include "nmg/results/csv_table.h"

#include <cmath>

#include "nmg/core/input_error.h"
#include "nmg/results/csv_lines.h"

namespace nmg::results {

namespace {

std::vector<std::string> parse_header(std::string_view line, const std::string& source) {
  std::vector<std::string> columns = header_names(line, source);
  if (columns.size() < 2 || columns[0] != "tick" || columns[1] != "time_s")
    throw InputError(source, line_name(0), "the header does not start with tick,time_s");
  return columns;
}

std::vector<double> parse_row(std::string_view line, std::size_t width, const std::string& source,
                              std::size_t index) {
  const std::vector<std::string_view> fields = row_fields(line, width, source, index);
  std::vector<double> row(width);
  for (std::size_t c = 0; c < width; ++c) row[c] = parse_number(fields[c], source, index, c);
  return row;
}

// Ticks are whole numbers, strictly increasing: the windows of the metrics rely on it.
void check_tick(const std::vector<std::vector<double>>& rows, const std::string& source, std::size_t index) {
  const double k = rows.back()[0];
  if (k != std::floor(k) || k < 0)
    throw InputError(source, line_name(index), "tick " + std::to_string(k) + " is not a whole number >= 0");
  if (rows.size() > 1 && k <= rows[rows.size() - 2][0])
    throw InputError(source, line_name(index), "tick does not increase");
}

}  // namespace

Table parse_csv_table(std::string_view text, const std::string& source) {
  const std::vector<std::string_view> lines = complete_lines(text);
  if (lines.empty()) return Table(source, {}, {});
  std::vector<std::string> columns = parse_header(lines[0], source);
  std::vector<std::vector<double>> rows;
  rows.reserve(lines.size() - 1);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    rows.push_back(parse_row(lines[i], columns.size(), source, i));
    check_tick(rows, source, i);
  }
  return Table(source, std::move(columns), std::move(rows));
}

}  // namespace nmg::results
