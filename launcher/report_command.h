#pragma once
// nmg report DIR: the results stage again for an earlier run's folder.
#include <string>

namespace nmg::launcher {

struct ReportOptions {
  std::string dir;
  bool plots = true;  // fig6.gp/png and comtrade/ (off: --no-plots)
};

// Recomputes timeseries.csv, the metrics in summary.json (keeping the run
// facts), fig6.gp/png and comtrade/ from DIR's time series and DIR/scenario.yaml,
// and prints a short summary. InputError (exit 2) if DIR is not a run folder.
int report_command(const ReportOptions& opt);

}  // namespace nmg::launcher
