#pragma once
// DIR/plots/: each metric against each varied field, one PNG each. A point
// is the mean over the seeds of the runs with that value (the other fields
// held: one line per combination of their values), its bar the seeds' min to
// max, and every seed's own value a dot. Only runs with status ok count.
// Flags count as 1 (true) and 0. The data and the gnuplot script are pure
// here; sweep_plots_draw.h starts gnuplot, as the Fig. 6 stage does.
#include <string>
#include <vector>

#include "nmg/sweep/sweep_runs.h"
#include "nmg/sweep/sweep_table.h"

namespace nmg::sweep {

struct PlotPoint {
  double x = 0;
  std::vector<double> ys;  // one per seed that gave a value
  double mean() const;
  double min() const;
  double max() const;
};

struct PlotSeries {
  std::string label;  // the other fields' values, or "" when only one field varies
  std::vector<PlotPoint> points;
};

struct SweepPlot {
  std::string metric, field;
  std::string png_file;               // relative to DIR/plots
  std::vector<std::string> x_labels;  // a field of words: its values, plotted at x = 0, 1, ...
  std::vector<PlotSeries> series;
};

// A name for a file: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_name_part(const std::string& s);

// Every (metric, field) pair with at least one value; none when no field varies.
std::vector<SweepPlot> sweep_plots(const SweepPlan& plan, const std::vector<RunResult>& results);

// One gnuplot script drawing them all, run in DIR/plots (data inline).
std::string plots_script(const std::vector<SweepPlot>& plots, const std::string& title);

}  // namespace nmg::sweep
