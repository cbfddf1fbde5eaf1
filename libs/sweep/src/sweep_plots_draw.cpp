#include "nmg/sweep/sweep_plots_draw.h"

#include <filesystem>
#include <fstream>

#include "nmg/results/program_runner.h"
#include "nmg/sweep/sweep_plots.h"

namespace nmg::sweep {

namespace fs = std::filesystem;

DrawnPlots draw_plots(const std::string& dir, const SweepPlan& plan, const std::vector<RunResult>& results,
                      const std::string& gnuplot) {
  const fs::path folder = fs::path(dir) / "plots";
  fs::create_directories(folder);
  // Earlier plots would pass for this collection's.
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".png") fs::remove(e.path());
  const std::vector<SweepPlot> plots = sweep_plots(plan, results);
  DrawnPlots drawn;
  if (plots.empty()) return drawn;
  std::ofstream(folder / "plots.gp") << plots_script(plots, plan.name);
  const results::ProgramResult run = results::run_program({gnuplot, "plots.gp"}, folder.string());
  if (!run.ok()) {
    std::string said = run.output.substr(0, 1000);
    while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
    drawn.error = gnuplot + (run.started ? " failed (exit " + std::to_string(run.exit_code) + ")" : " did not run") +
                  ": " + said;
    return drawn;
  }
  for (const auto& p : plots) drawn.count += fs::exists(folder / p.png_file) ? 1 : 0;
  if (drawn.count != plots.size())
    drawn.error = gnuplot + " drew " + std::to_string(drawn.count) + " of " + std::to_string(plots.size()) + " plots";
  return drawn;
}

}  // namespace nmg::sweep
