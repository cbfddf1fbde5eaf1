#include "nmg/results/csv_table.h"

#include <cmath>
#include <optional>
#include <sstream>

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

// Appends the row's numbers to `values`.
void parse_row(std::string_view line, std::size_t width, const std::string& source, std::size_t index,
               std::vector<double>& values) {
  const std::vector<std::string_view> fields = row_fields(line, width, source, index);
  for (std::size_t c = 0; c < width; ++c) values.push_back(parse_number(fields[c], source, index, c));
}

// Ticks are whole numbers, strictly increasing: the windows of the metrics rely on it.
void check_tick(double k, std::optional<double> previous, const std::string& source, std::size_t index) {
  if (k != std::floor(k) || k < 0)
    throw InputError(source, line_name(index), "tick " + std::to_string(k) + " is not a whole number >= 0");
  if (previous && k <= *previous) throw InputError(source, line_name(index), "tick does not increase");
}

// The next line ended by '\n' (without it, nor a trailing '\r'); false at the
// end, also for a last line without its newline (a process killed mid-write).
bool next_complete_line(std::istream& in, std::string& line, const std::string& source) {
  if (!std::getline(in, line)) {
    if (in.bad()) throw InputError(source, "file", "read error");
    return false;
  }
  if (in.eof()) return false;  // getline ran into the end before a newline
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

}  // namespace

Table parse_csv_table(std::istream& in, const std::string& source) {
  std::string line;
  if (!next_complete_line(in, line, source)) return Table::row_major(source, {}, {});
  std::vector<std::string> columns = parse_header(line, source);
  std::vector<double> values;
  std::optional<double> previous_tick;
  for (std::size_t i = 1; next_complete_line(in, line, source); ++i) {
    parse_row(line, columns.size(), source, i, values);
    const double k = values[values.size() - columns.size()];
    check_tick(k, previous_tick, source, i);
    previous_tick = k;
  }
  values.shrink_to_fit();
  return Table::row_major(source, std::move(columns), std::move(values));
}

Table parse_csv_table(std::string_view text, const std::string& source) {
  std::istringstream in{std::string(text)};
  return parse_csv_table(in, source);
}

}  // namespace nmg::results
