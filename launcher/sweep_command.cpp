#include "sweep_command.h"

#include <cstdio>
#include <filesystem>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"
#include "nmg/sweep/sweep_folder.h"
#include "nmg/sweep/sweep_plots_draw.h"
#include "nmg/sweep/sweep_spec.h"
#include "sweep_local.h"
#include "sweep_slurm.h"

namespace nmg::launcher {

namespace fs = std::filesystem;

namespace {

// sweep.csv and plots/ from whatever results DIR holds; a closing line.
void collect(const std::string& dir, const sweep::SweepPlan& plan) {
  const std::vector<sweep::RunResult> results = sweep::read_results(dir, plan);
  sweep::write_sweep_csv(dir, plan, results);
  const sweep::DrawnPlots plots = sweep::draw_plots(dir, plan, results);
  if (!plots.error.empty()) std::fprintf(stderr, "nmg sweep: warning: plots not drawn: %s\n", plots.error.c_str());
  std::size_t ok = 0, failed = 0, timeout = 0, pending = 0;
  for (const auto& r : results) {
    if (!r.verdict) ++pending;
    else if (r.verdict->status == sweep::RunStatus::Ok) ++ok;
    else if (r.verdict->status == sweep::RunStatus::Timeout) ++timeout;
    else ++failed;
  }
  std::fprintf(stderr, "nmg sweep: %s: %zu runs: %zu ok, %zu failed, %zu timed out, %zu pending; %s/sweep.csv, %zu plots\n",
               plan.name.c_str(), results.size(), ok, failed, timeout, pending, dir.c_str(), plots.count);
}

}  // namespace

int sweep_command(const SweepOptions& opt) {
  if (!opt.collect_dir.empty()) {
    if (!opt.sweep_file.empty() || !opt.out_dir.empty())
      throw InputError("(command line)", "--collect", "takes the sweep folder alone, without a sweep file or --out");
    check_input_folder(opt.collect_dir, "--collect");
    collect(opt.collect_dir, sweep::read_plan(opt.collect_dir));
    return 0;
  }
  if (opt.sweep_file.empty()) throw InputError("(command line)", "SWEEP", "a sweep file is required (or --collect DIR)");
  if (opt.out_dir.empty()) throw InputError("(command line)", "--out", "the sweep folder is required");
  if (opt.backend != "local" && opt.backend != "slurm")
    throw InputError("(command line)", "--backend", "must be local or slurm, not '" + opt.backend + "'");
  const sweep::SweepSpec spec = sweep::load_sweep(opt.sweep_file);
  const sweep::SweepPlan plan = sweep::expand_runs(spec);
  sweep::write_plan(opt.out_dir, plan);
  // Resume: a run whose run.yaml is unchanged and that has a result is not run again.
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < plan.runs.size(); ++i) {
    bool done = sweep::prepare_run(opt.out_dir, spec.base, plan, plan.runs[i]);
    if (done && opt.retry_failed) {
      const sweep::RunResult r = sweep::read_result(opt.out_dir, plan, plan.runs[i]);
      done = r.verdict && r.verdict->status == sweep::RunStatus::Ok;
    }
    if (!done) todo.push_back(i);
  }
  std::fprintf(stderr, "nmg sweep: %s: %zu runs (%zu points x %zu seeds), %zu to run, %s, %s backend\n",
               plan.name.c_str(), plan.runs.size(), plan.runs.size() / spec.seeds.size(), spec.seeds.size(),
               todo.size(), sweep::to_string(spec.mode).c_str(), opt.backend.c_str());
  const std::string nmg = (fs::path(opt.bin_dir) / "nmg").string();
  if (opt.backend == "slurm") return submit_slurm(opt.out_dir, plan, todo, nmg, opt.slurm, !opt.no_submit);
  const bool finished = run_local(opt.out_dir, plan, todo, opt.jobs, nmg);
  collect(opt.out_dir, plan);
  if (!finished) std::fprintf(stderr, "nmg sweep: interrupted; the same command resumes the sweep\n");
  return finished ? 0 : 1;
}

}  // namespace nmg::launcher
