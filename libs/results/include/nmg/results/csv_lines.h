#pragma once
// The pieces every CSV reader of this library shares: complete lines, fields
// and numbers, with errors naming the file and the line (docs/outputs.md).
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace nmg::results {

// The lines of text ended by '\n' (a trailing '\r' removed); a last line
// without its newline (a process killed mid-write) is left out.
std::vector<std::string_view> complete_lines(std::string_view text);
std::vector<std::string_view> split_fields(std::string_view line);
// "line N" for the line at 0-based index `index`: the InputError field.
std::string line_name(std::size_t index);
// A %.17g number (also nan, -nan, inf); InputError naming `source`, the line
// and the 0-based column otherwise.
double parse_number(std::string_view field, const std::string& source, std::size_t line, std::size_t column);

// The column names of a header line (line 0); InputError if one is empty or repeats.
std::vector<std::string> header_names(std::string_view line, const std::string& source);
// The fields of the line at `index`; InputError unless there are `width` of them.
std::vector<std::string_view> row_fields(std::string_view line, std::size_t width, const std::string& source,
                                         std::size_t index);

}  // namespace nmg::results
