#pragma once
// The short human-readable summary `nmg report` prints.
#include <string>
#include <vector>

#include "nmg/results/closings.h"
#include "nmg/results/metrics.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

// `facts`: a line about the run itself (completed, times); `written`: the
// files produced; `warnings`: what went wrong on the way (plot, ...);
// `closings`: closings.csv, shown as a table.
std::string report_text(const Scenario& s, const Metrics& m, const std::vector<ClosingRecord>& closings,
                        const std::string& facts, const std::vector<std::string>& written,
                        const std::vector<std::string>& warnings);

// The closings table alone: one line per closing (breaker, time, max |angle|,
// slip, max |dv|, peak current, inrush ratio, verdict).
std::string closings_text(const Scenario& s, const std::vector<ClosingRecord>& closings);

}  // namespace nmg::results
