#include "nmg/results/run_results.h"

#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "nmg/results/comtrade_writer.h"
#include "nmg/results/fig6_data.h"
#include "nmg/results/fig6_script.h"
#include "nmg/results/merged_timeseries.h"
#include "nmg/results/metrics_json.h"
#include "nmg/results/program_runner.h"
#include "nmg/results/run_folder.h"

namespace nmg::results {

namespace {

namespace fs = std::filesystem;

// Wall seconds of each part of the stage, for summary.json's results_wall_s (docs/outputs.md).
class StageClock {
 public:
  double lap() {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - last_).count();
    last_ = now;
    return s;
  }

 private:
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

void write_file(const fs::path& path, const std::function<void(std::ostream&)>& write) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  write(out);
  out.flush();
  if (!out) throw std::runtime_error("error writing " + path.string());
}

void write_comtrade(const fs::path& dir, const RunTables& t, const Scenario& s, const RunResults& r,
                    double f_star_hz) {
  const ComtradeRecord rec = comtrade_record(t, s, r.metrics.breaker_close_time_s, f_star_hz);
  fs::create_directories(dir / "comtrade");
  write_file(dir / "comtrade/nmg.cfg", [&](std::ostream& o) { write_comtrade_cfg(o, rec); });
  write_file(dir / "comtrade/nmg.dat", [&](std::ostream& o) { write_comtrade_dat(o, rec); });
}

// What a program said, trimmed for a one-line message.
std::string said(std::string output) {
  constexpr std::size_t kMaxLength = 1000;
  while (!output.empty() && std::isspace(static_cast<unsigned char>(output.back()))) output.pop_back();
  if (output.size() > kMaxLength) output = output.substr(0, kMaxLength) + " ...";
  return output;
}

// The plot's failure as a message, or an empty string.
std::string draw_fig6(const fs::path& dir, const RunTables& t, const Scenario& s, RunResults& r,
                      const ResultsOptions& o) {
  const Fig6Plot plot = fig6_plot(t.plant, s, r.metrics.breaker_close_time_s, o.metrics.v_star_v, t.closings);
  write_file(dir / plot.data_file, [&](std::ostream& out) {
    write_fig6_data(out, t.plant, fig6_columns(plot), static_cast<std::size_t>(s.plot_max_rows));
  });
  write_file(dir / "fig6.gp", [&](std::ostream& out) { out << fig6_script(plot); });
  r.written.insert(r.written.end(), {plot.data_file, "fig6.gp"});
  const ProgramResult run = run_program({o.gnuplot, "fig6.gp"}, dir.string());
  if (!run.ok())
    return o.gnuplot + (run.started ? " failed (exit " + std::to_string(run.exit_code) + ")" : " did not run") +
           ": " + said(run.output);
  if (!fs::exists(dir / plot.png_file)) return o.gnuplot + " wrote no " + plot.png_file + ": " + said(run.output);
  return "";
}

// fig6.gp and fig6.png, or the reason why not as plot_error and a warning.
void add_fig6(const fs::path& dir, const RunTables& t, const Scenario& s, const ResultsOptions& o, RunResults& r) {
  std::string plot_error;
  try {
    plot_error = draw_fig6(dir, t, s, r, o);
  } catch (const std::exception& e) {
    plot_error = e.what();
  }
  if (plot_error.empty()) {
    r.written.push_back("fig6.png");
  } else {
    r.summary_fields["plot_error"] = plot_error;
    r.warnings.push_back("fig6.png not drawn: " + plot_error);
  }
}

// What an earlier results stage wrote in a run folder: nothing of it may
// pass for this run's, even if this stage fails.
void remove_earlier_outputs(const fs::path& dir) {
  if (!fs::exists(dir / "plant.csv")) return;  // not a run folder: touch nothing
  for (const char* f : {"timeseries.csv", "fig6.csv", "fig6.gp", "fig6.png", "comtrade/nmg.cfg", "comtrade/nmg.dat"})
    fs::remove(dir / f);
}

}  // namespace

RunResults write_run_results(const std::string& dir, const Scenario& s, bool completed,
                             const ResultsOptions& options) {
  StageClock clock;
  remove_earlier_outputs(dir);
  const RunTables tables = load_run_tables(dir, s);
  RunResults r;
  r.metrics = compute_metrics(tables, s, options.metrics, completed);
  r.summary_fields = metrics_to_json(r.metrics, options.metrics);
  r.summary_fields.update(closings_to_json(tables.closings));
  r.closings = tables.closings;
  nlohmann::json wall;
  wall["tables_and_metrics"] = clock.lap();
  write_file(fs::path(dir) / "timeseries.csv", [&](std::ostream& o) { write_merged_timeseries(o, tables, s); });
  r.written = {"timeseries.csv"};
  wall["timeseries_csv"] = clock.lap();
  if (options.plots) {
    write_comtrade(dir, tables, s, r, options.metrics.f_star_hz);
    r.written.insert(r.written.end(), {"comtrade/nmg.cfg", "comtrade/nmg.dat"});
    wall["comtrade"] = clock.lap();
    add_fig6(dir, tables, s, options, r);
    wall["fig6"] = clock.lap();
  }
  r.summary_fields["results_wall_s"] = wall;
  return r;
}

}  // namespace nmg::results
