#pragma once
// `nmg bench-lockstep`: the cost of the lockstep exchange over DDS against the
// same stand-in dynamics run in one process, measured in one go.
#include <string>

namespace nmg::launcher {

struct BenchOptions {
  std::string scenario_path;
  std::string bin_dir;
  std::string work_dir;  // where the DDS run writes its outputs
};

int bench_lockstep(const BenchOptions& opt);

}  // namespace nmg::launcher
