#include "nmg/recording/output_files.h"

namespace nmg::recording {

std::string timeseries_path(const std::string& out_dir, ProcessId p) { return out_dir + "/" + to_string(p) + ".csv"; }

std::string events_path(const std::string& out_dir, ProcessId p) {
  return out_dir + "/events_" + to_string(p) + ".jsonl";
}

std::string waveforms_path(const std::string& out_dir) { return out_dir + "/waveforms.csv"; }

std::string closings_path(const std::string& out_dir) { return out_dir + "/closings.csv"; }

}  // namespace nmg::recording
