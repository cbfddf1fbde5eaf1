#pragma once
// The Slurm backend of `nmg sweep`: writes DIR/slurm/ (runs.txt, run_array.sh,
// logs/) for the runs still to do and submits the array with sbatch when it
// is on PATH (unless told not to); `nmg sweep --collect DIR` gathers the
// results later. The array task runs exactly what the local backend runs.
#include <string>
#include <vector>

#include "nmg/sweep/slurm_files.h"
#include "nmg/sweep/sweep_runs.h"

namespace nmg::launcher {

// 0 written (and submitted if asked and possible), 1 sbatch failed.
int submit_slurm(const std::string& dir, const sweep::SweepPlan& plan, const std::vector<std::size_t>& todo,
                 const std::string& nmg, const sweep::SlurmResources& resources, bool submit);

}  // namespace nmg::launcher
