#pragma once
// The plant's progress, as a small JSON file in the output folder that the
// launcher (progress line) and tests read; written by atomic rename.
#include <cstdint>
#include <optional>
#include <string>

namespace nmg::recording {

struct Progress {
  std::int64_t tick = 0;
  std::int64_t last_tick = 0;
  double sim_time_s = 0;
  double wall_time_s = 0;
};

std::optional<Progress> read_progress(const std::string& out_dir);
void write_progress(const std::string& out_dir, const Progress& p);

}  // namespace nmg::recording
