#include "nmg/sweep/sweep_folder.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "nmg/core/input_error.h"
#include "nmg/sweep/run_scenario.h"

namespace nmg::sweep {

namespace fs = std::filesystem;

namespace {

std::optional<std::string> read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Whole or not at all: a reader (a resumed sweep, --collect during a Slurm job) never sees half a file.
void write_whole(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

// The end of `nmg run`'s output: its last lines say why it failed.
constexpr std::size_t kOutputTail = 16384;

std::string header_of(const SweepPlan& plan, const SweepRun& run, const std::string& base_file) {
  std::string h = "Run " + run.id + " of sweep " + plan.name + " (nmg sweep, docs/sweeps.md): " + base_file + "\n";
  for (const auto& [path, value] : run.values) h += "  " + path + " = " + value + "\n";
  h += "  seed = " + std::to_string(run.seed) + "\n";
  return h;
}

}  // namespace

std::string run_dir(const std::string& dir, const SweepRun& run) { return dir + "/runs/" + run.id; }

void write_plan(const std::string& dir, const SweepPlan& plan) {
  std::error_code ec;
  fs::create_directories(fs::path(dir) / "runs", ec);
  if (ec) throw InputError(dir, "--out", "cannot create the sweep folder: " + ec.message());
  write_whole(fs::path(dir) / "plan.json", plan_to_json(plan).dump(2) + "\n");
}

SweepPlan read_plan(const std::string& dir) {
  const fs::path path = fs::path(dir) / "plan.json";
  const auto text = read_text(path);
  if (!text) throw InputError(path.string(), "(file)", "cannot be opened: is this a sweep folder (nmg sweep --out)?");
  try {
    return plan_from_json(nlohmann::json::parse(*text));
  } catch (const std::exception& e) {
    throw InputError(path.string(), "(file)", e.what());
  }
}

bool prepare_run(const std::string& dir, const std::string& base_file, const SweepPlan& plan, const SweepRun& run) {
  const fs::path folder = run_dir(dir, run);
  fs::create_directories(folder);
  const std::string text = run_scenario_yaml(base_file, run.values, run.seed, header_of(plan, run, base_file));
  const fs::path scenario = folder / "run.yaml";
  const bool same = read_text(scenario) == text;
  if (!same) {
    clear_exit_status(folder.string());
    write_whole(scenario, text);
  }
  return same && fs::exists(folder / "exit_status");
}

void write_exit_status(const std::string& run_folder, const ExitStatus& e) {
  write_whole(fs::path(run_folder) / "exit_status", exit_status_text(e));
}

void clear_exit_status(const std::string& run_folder) { fs::remove(fs::path(run_folder) / "exit_status"); }

RunResult read_result(const std::string& dir, const SweepPlan& plan, const SweepRun& run) {
  const fs::path folder = run_dir(dir, run);
  RunResult r;
  const auto status_text = read_text(folder / "exit_status");
  const auto status = status_text ? parse_exit_status(*status_text) : std::nullopt;
  if (!status) return r;  // not run yet, or still running
  if (const auto summary = read_text(folder / "summary.json")) {
    try {
      r.summary = nlohmann::json::parse(*summary);
    } catch (const std::exception&) {
      // A run killed while writing it: no metrics, the verdict says why.
    }
  }
  std::string output = read_text(folder / "nmg_run.out").value_or("");
  if (output.size() > kOutputTail) output = output.substr(output.size() - kOutputTail);
  r.verdict = run_verdict(*status, r.summary, output, plan.timeout_s);
  r.wall_time_s = status->wall_time_s;
  return r;
}

std::vector<RunResult> read_results(const std::string& dir, const SweepPlan& plan) {
  std::vector<RunResult> out;
  for (const auto& run : plan.runs) out.push_back(read_result(dir, plan, run));
  return out;
}

void write_sweep_csv(const std::string& dir, const SweepPlan& plan, const std::vector<RunResult>& results) {
  write_whole(fs::path(dir) / "sweep.csv", sweep_csv(plan, results));
}

}  // namespace nmg::sweep
