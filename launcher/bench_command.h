#pragma once
// `nmg bench-lockstep`: the cost of the lockstep exchange over DDS against the
// same stand-in dynamics run in one process, measured in one go.
#include <string>

namespace nmg::launcher {

struct BenchOptions {
  std::string scenario_path;
  std::string bin_dir;
  // Where the DDS runs write their outputs, kept; empty: a fresh folder under $TMPDIR,
  // removed at the end, so two benches never share one and none is left behind.
  std::string work_dir;
  // Simulated seconds of both runs; 0 keeps the scenario's. Long enough by
  // default that the first few hundred ticks after start-up, measured about
  // 30 % slower per tick (cause not pinned down), weigh little in the median.
  double duration_s = 30.0;
  // Also a DDS-Security run of the same scenario, and the ratio secure / plain.
  bool secure = false;
  // Also the same run across test hosts (UDPv4 between network namespaces,
  // docs/deployment.md), and the ratio test hosts / one host.
  bool netns_hosts = false;
};

int bench_lockstep(const BenchOptions& opt);

}  // namespace nmg::launcher
