#pragma once
// The short human-readable summary `nmg report` prints.
#include <string>
#include <vector>

#include "nmg/results/metrics.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

// `facts`: a line about the run itself (completed, times); `written`: the
// files produced; `warnings`: what went wrong on the way (plot, ...).
std::string report_text(const Scenario& s, const Metrics& m, const std::string& facts,
                        const std::vector<std::string>& written, const std::vector<std::string>& warnings);

}  // namespace nmg::results
