#pragma once
// Runs the plant, agent and relay cores of a scenario in one process, in
// lockstep, with the same link model and the same recorders as the DDS run:
// its outputs must be byte-identical to a DDS run's with the same seed.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "nmg/scenario/scenario.h"

namespace nmg::models {

struct InProcessStats {
  Tick ticks = 0;
  std::vector<std::int64_t> tick_ns;  // wall time of each tick's exchange and logic
  bool stopped = false;               // stop_requested said so before the last tick
};

// out_dir empty: nothing is written (benchmarks). stop_requested, asked before every tick
// (e.g. a signal came), ends the run there with what it has written.
InProcessStats run_in_process(const Scenario& s, const std::string& out_dir, std::int64_t run_epoch_ns,
                              const std::function<bool()>& stop_requested = {});

}  // namespace nmg::models
