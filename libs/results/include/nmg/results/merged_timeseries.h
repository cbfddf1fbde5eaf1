#pragma once
// timeseries.csv: every process's time series in one table, joined on tick.
// The plant's columns, then each agent's prefixed agent<i>_ and each relay's
// prefixed relay<b>_ (in the scenario's order, for the files that exist),
// one row per plant row; a process with no row at that tick leaves its
// fields empty. tick as an integer, time_s %.6f, values %.17g, as recorded.
#include <ostream>

#include "nmg/results/run_tables.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

void write_merged_timeseries(std::ostream& out, const RunTables& t, const Scenario& s);

}  // namespace nmg::results
