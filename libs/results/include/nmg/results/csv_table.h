#pragma once
// Parses the CSV text of one time series as recording::CsvRecorder writes it: a
// header `tick,time_s,<columns>`, then one line of numbers per row (%.17g,
// so also nan, -nan, inf). A process killed mid-write leaves a last line
// without its newline: that line is dropped, whatever it holds (an empty
// file or a cut header gives a table without columns). Anything else
// malformed is an InputError naming `source` and the line.
#include <istream>
#include <string>
#include <string_view>

#include "nmg/results/table.h"

namespace nmg::results {

// Read a line at a time: the file is never held whole.
Table parse_csv_table(std::istream& in, const std::string& source);
Table parse_csv_table(std::string_view text, const std::string& source);

}  // namespace nmg::results
