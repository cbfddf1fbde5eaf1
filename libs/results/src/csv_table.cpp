#include "nmg/results/csv_table.h"

#include <charconv>
#include <cmath>
#include <unordered_set>

#include "nmg/core/input_error.h"

namespace nmg::results {

namespace {

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (std::size_t comma = line.find(','); comma != std::string_view::npos; comma = line.find(',', start)) {
    out.push_back(line.substr(start, comma - start));
    start = comma + 1;
  }
  out.push_back(line.substr(start));
  return out;
}

// The complete lines of text (each ended by '\n'; a trailing '\r' removed).
std::vector<std::string_view> complete_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  for (std::size_t nl = text.find('\n'); nl != std::string_view::npos; nl = text.find('\n', start)) {
    std::string_view line = text.substr(start, nl - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = nl + 1;
  }
  return lines;
}

std::string line_name(std::size_t index) { return "line " + std::to_string(index + 1); }

std::vector<std::string> parse_header(std::string_view line, const std::string& source) {
  std::vector<std::string> columns;
  std::unordered_set<std::string_view> seen;
  for (std::string_view f : split_fields(line)) {
    if (f.empty()) throw InputError(source, line_name(0), "empty column name in the header");
    if (!seen.insert(f).second) throw InputError(source, line_name(0), "column '" + std::string(f) + "' repeats");
    columns.emplace_back(f);
  }
  if (columns.size() < 2 || columns[0] != "tick" || columns[1] != "time_s")
    throw InputError(source, line_name(0), "the header does not start with tick,time_s");
  return columns;
}

double parse_number(std::string_view field, const std::string& source, std::size_t line, std::size_t column) {
  double v = 0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw InputError(source, line_name(line),
                     "field " + std::to_string(column + 1) + " '" + std::string(field) + "' is not a number");
  return v;
}

std::vector<double> parse_row(std::string_view line, std::size_t width, const std::string& source,
                              std::size_t index) {
  const std::vector<std::string_view> fields = split_fields(line);
  if (fields.size() != width)
    throw InputError(source, line_name(index),
                     std::to_string(fields.size()) + " fields where the header has " + std::to_string(width));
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
