#pragma once
// Draws DIR/plots/ (sweep_plots.h) with gnuplot, the program the Fig. 6
// stage uses (libs/results program_runner.h), replacing earlier plots.
#include <string>
#include <vector>

#include "nmg/sweep/sweep_runs.h"
#include "nmg/sweep/sweep_table.h"

namespace nmg::sweep {

struct DrawnPlots {
  std::size_t count = 0;
  std::string error;  // empty if drawn (or nothing to draw)
};

DrawnPlots draw_plots(const std::string& dir, const SweepPlan& plan, const std::vector<RunResult>& results,
                      const std::string& gnuplot = "/usr/bin/gnuplot");

}  // namespace nmg::sweep
