#pragma once
// Where each process writes in the run's output folder.
#include <cstdint>
#include <string>

#include "nmg/core/process_id.h"

namespace nmg::recording {

std::string timeseries_path(const std::string& out_dir, ProcessId p);  // <name>.csv
std::string events_path(const std::string& out_dir, ProcessId p);      // events_<name>.jsonl
std::string waveforms_path(const std::string& out_dir);                 // waveforms.csv (the plant's)
std::string closings_path(const std::string& out_dir);                  // closings.csv (the plant's)

}  // namespace nmg::recording
