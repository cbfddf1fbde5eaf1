#pragma once
// Fast DDS leaves its shared-memory files in /dev/shm when a participant is
// killed (brief section 6), and `fastdds shm clean` leaves the port files.
// After a run the launcher removes every Fast DDS file that no live process
// has open or mapped: a live participant always holds its files open or
// mapped, so a concurrent run's files are never touched, and files left by
// an earlier killed run are collected too.
#include <set>
#include <string>
#include <vector>

namespace nmg::launcher {

class ShmJanitor {
 public:
  explicit ShmJanitor(std::string dir = "/dev/shm") : dir_(std::move(dir)) {}
  // Removes the unused Fast DDS files; returns their names.
  std::vector<std::string> clean() const;

 private:
  std::string dir_;
};

bool is_fastdds_shm_file(const std::string& name);
// Every /dev/shm path some live process has open or mapped.
std::set<std::string> shm_paths_in_use(const std::string& dir);

}  // namespace nmg::launcher
