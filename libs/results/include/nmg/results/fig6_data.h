#pragma once
// fig6.csv: the columns fig6.gp draws, so that gnuplot reads a small file
// rather than all of plant.csv once per line (35 lines: 37 s of a 600 s run's
// results stage went there). Up to `max_rows` recorded rows are copied as
// they are; a longer run is written as its min/max envelope: the rows cut
// into max_rows / 2 consecutive buckets, each written as two rows, the
// bucket's first time with every column's minimum, then its last time with
// every maximum. With buckets narrower than a pixel the drawn envelope is the
// picture of the full line, spikes of a single tick included.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "nmg/results/fig6_script.h"
#include "nmg/results/table.h"

namespace nmg::results {

// The plant columns the plot's lines read, each once, in panel then IBR order.
std::vector<std::string> fig6_columns(const Fig6Plot& plot);

// Writes time_s and `columns` of `plant` (each must exist); max_rows >= 2.
void write_fig6_data(std::ostream& out, const Table& plant, const std::vector<std::string>& columns,
                     std::size_t max_rows);

}  // namespace nmg::results
