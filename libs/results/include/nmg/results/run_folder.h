#pragma once
// Reading a run folder (docs/outputs.md): the file I/O behind the pure
// functions of this library.
#include <string>

#include "nmg/results/run_tables.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

// The whole file; InputError naming it if it cannot be read.
std::string read_text_file(const std::string& path);
Table read_csv_table(const std::string& path);

// plant.csv (required: InputError if missing) and every agent<i>.csv and
// relay<b>.csv of the scenario's IBRs and breakers that exists, and
// closings.csv if it exists (older runs have none).
RunTables load_run_tables(const std::string& dir, const Scenario& s);

}  // namespace nmg::results
