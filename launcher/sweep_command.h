#pragma once
// `nmg sweep`: many runs of one base scenario (docs/sweeps.md). The sweep
// file is read and expanded by libs/sweep; this runs the runs (sweep_local.h)
// or hands them to Slurm (sweep_slurm.h), then gathers sweep.csv and the plots.
#include <string>

#include "nmg/sweep/slurm_files.h"

namespace nmg::launcher {

struct SweepOptions {
  std::string sweep_file;
  std::string out_dir;
  std::string collect_dir;       // --collect: only gather the results of DIR
  std::string backend = "local";
  int jobs = 1;
  bool retry_failed = false;     // run again the runs whose status is not ok
  bool no_submit = false;        // slurm: write DIR/slurm/ only
  sweep::SlurmResources slurm;
  std::string bin_dir;           // where nmg itself lives
};

// 0: every run has a result (whatever its status) or the Slurm job was written;
// 1: interrupted; 2: bad input (InputError propagates to the caller).
int sweep_command(const SweepOptions& opt);

}  // namespace nmg::launcher
