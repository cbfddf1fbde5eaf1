#pragma once
// The sweep file (docs/sweeps.md): a base scenario, the fields to vary (each
// a list, a range or random samples), the seeds of every point, how each run
// runs and how long it may take. Checked like a scenario: every problem is an
// InputError naming the file, the field and the problem.
#include <cstdint>
#include <string>
#include <vector>

namespace nmg::sweep {

enum class RunMode { InProcess, Dds };
std::string to_string(RunMode m);

struct VariedField {
  std::string path;                 // dotted scenario path, e.g. communication.t_com_ms
  std::vector<std::string> values;  // as the run's scenario writes them
};

struct SweepSpec {
  std::string file;  // the sweep file
  std::string name;  // for titles; the file's stem if not given
  std::string base;  // the base scenario, absolute
  RunMode mode = RunMode::InProcess;
  std::vector<std::int64_t> seeds{1};
  // Chosen: a run that takes longer is killed and recorded as a timeout. An hour is over a
  // hundred times the averaged paper case's wall time here, in process
  // (docs/sweeps.md, "Resources per run"): only a hung run reaches it.
  double timeout_s = 3600;
  std::vector<VariedField> fields;  // in the file's order; the points are their product
};

// The limit on points x seeds: a typo in a range must not plan a billion runs.
inline constexpr std::size_t kMaxRuns = 100000;

// Reads and checks the sweep file and its base scenario (which must itself be valid).
SweepSpec load_sweep(const std::string& file);

}  // namespace nmg::sweep
