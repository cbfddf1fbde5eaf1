#include "nmg/results/csv_lines.h"

#include <charconv>
#include <unordered_set>

#include "nmg/core/input_error.h"

namespace nmg::results {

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

double parse_number(std::string_view field, const std::string& source, std::size_t line, std::size_t column) {
  double v = 0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, v);
  if (field.empty() || ec != std::errc() || ptr != end)
    throw InputError(source, line_name(line),
                     "field " + std::to_string(column + 1) + " '" + std::string(field) + "' is not a number");
  return v;
}

std::vector<std::string> header_names(std::string_view line, const std::string& source) {
  std::vector<std::string> columns;
  std::unordered_set<std::string_view> seen;
  for (std::string_view f : split_fields(line)) {
    if (f.empty()) throw InputError(source, line_name(0), "empty column name in the header");
    if (!seen.insert(f).second) throw InputError(source, line_name(0), "column '" + std::string(f) + "' repeats");
    columns.emplace_back(f);
  }
  return columns;
}

std::vector<std::string_view> row_fields(std::string_view line, std::size_t width, const std::string& source,
                                         std::size_t index) {
  std::vector<std::string_view> fields = split_fields(line);
  if (fields.size() != width)
    throw InputError(source, line_name(index),
                     std::to_string(fields.size()) + " fields where the header has " + std::to_string(width));
  return fields;
}

}  // namespace nmg::results
