#include "sweep_slurm.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "nmg/results/program_runner.h"

namespace nmg::launcher {

namespace fs = std::filesystem;

namespace {

// The first `name` on PATH that can be executed, else empty.
std::string on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    const std::string candidate = (d.empty() ? "." : d) + "/" + name;
    if (access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return "";
}

std::string joined(const std::vector<std::string>& argv) {
  std::string out;
  for (const auto& a : argv) out += (out.empty() ? "" : " ") + a;
  return out;
}

}  // namespace

int submit_slurm(const std::string& dir, const sweep::SweepPlan& plan, const std::vector<std::size_t>& todo,
                 const std::string& nmg, const sweep::SlurmResources& resources, bool submit) {
  const fs::path slurm = fs::absolute(fs::path(dir) / "slurm");
  fs::create_directories(slurm / "logs");
  std::vector<std::string> ids;
  for (std::size_t i : todo) ids.push_back(plan.runs[i].id);
  sweep::SlurmJob job{nmg, fs::absolute(dir).lexically_normal().string(), fs::current_path().string(), ids.size(),
                      resources};
  std::ofstream(slurm / "runs.txt") << sweep::runs_list(ids);
  const fs::path script = slurm / "run_array.sh";
  std::ofstream(script) << sweep::array_script(job, plan);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add);
  if (ids.empty()) {
    std::fprintf(stderr, "nmg sweep: every run has a result; nothing to submit\n");
    return 0;
  }
  const std::string sbatch = on_path("sbatch");
  const std::vector<std::string> argv = sweep::sbatch_arguments(sbatch.empty() ? "sbatch" : sbatch, job);
  if (!submit || sbatch.empty()) {
    std::fprintf(stderr, "nmg sweep: %zu runs written to %s (%s); submit them with:\n  %s\nthen gather them with: "
                         "nmg sweep --collect %s\n",
                 ids.size(), slurm.c_str(), submit ? "sbatch is not on PATH" : "--no-submit", joined(argv).c_str(),
                 job.sweep_dir.c_str());
    return 0;
  }
  const results::ProgramResult r = results::run_program(argv, fs::current_path().string());
  std::fprintf(stderr, "nmg sweep: %s: %s", joined(argv).c_str(), r.output.c_str());
  if (!r.ok()) return 1;
  std::fprintf(stderr, "nmg sweep: %zu runs submitted; gather them with: nmg sweep --collect %s\n", ids.size(),
               job.sweep_dir.c_str());
  return 0;
}

}  // namespace nmg::launcher
