#pragma once
// Runs the plant, agent and relay cores of a scenario in one process, in
// lockstep, with the same link model and the same recorders as the DDS run:
// its outputs must be byte-identical to a DDS run's with the same seed.
#include <cstdint>
#include <string>
#include <vector>

#include "nmg/scenario/scenario.h"

namespace nmg::models {

struct InProcessStats {
  Tick ticks = 0;
  std::vector<std::int64_t> tick_ns;  // wall time of each tick's exchange and logic
};

// out_dir empty: nothing is written (benchmarks).
InProcessStats run_in_process(const Scenario& s, const std::string& out_dir, std::int64_t run_epoch_ns);

}  // namespace nmg::models
