#pragma once
// The results stage of a run (and of `nmg report`): from the time series in
// a run folder, compute the metrics and write timeseries.csv, and unless
// ResultsOptions::plots is off, comtrade/nmg.cfg + nmg.dat, fig6.gp and fig6.png.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "nmg/results/closings.h"
#include "nmg/results/metrics.h"

namespace nmg::results {

struct ResultsOptions {
  MetricParams metrics;
  std::string gnuplot = "/usr/bin/gnuplot";  // Debian's gnuplot-nox (scripts/install_deps.sh)
  // fig6.gp + fig6.png (gnuplot) and comtrade/: most of the stage's time (docs/outputs.md,
  // "Results stage cost"); off for `nmg run --no-plots` and in sweeps. `nmg report` draws them later.
  bool plots = true;
};

struct RunResults {
  Metrics metrics;
  std::vector<ClosingRecord> closings;  // closings.csv, as read
  nlohmann::json summary_fields;      // the metrics, the closings, metric_parameters and plot_error if the plot failed
  std::vector<std::string> written;   // files written, relative to the run folder
  std::vector<std::string> warnings;  // e.g. the plot's failure
};

// InputError if a time series is malformed or plant.csv is missing; a plot
// that fails (no gnuplot, a gnuplot error) is only a warning and plot_error.
RunResults write_run_results(const std::string& dir, const Scenario& s, bool completed,
                             const ResultsOptions& options = {});

}  // namespace nmg::results
