#include "shm_cleanup.h"

#include <filesystem>
#include <fstream>

namespace nmg::launcher {

namespace fs = std::filesystem;

namespace {
std::set<std::string> fastdds_files(const std::string& dir) {
  std::set<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (is_fastdds_shm_file(name)) out.insert(name);
  }
  return out;
}
}  // namespace

bool is_fastdds_shm_file(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0;
}

std::set<std::string> shm_paths_in_use(const std::string& dir) {
  std::set<std::string> used;
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code fd_ec;
    for (const auto& fd : fs::directory_iterator(proc.path() / "fd", fd_ec)) {
      std::error_code link_ec;
      const fs::path target = fs::read_symlink(fd.path(), link_ec);
      if (!link_ec && target.string().rfind(dir + "/", 0) == 0) used.insert(target.filename().string());
    }
    std::ifstream maps(proc.path() / "maps");
    std::string line;
    while (std::getline(maps, line)) {
      const auto at = line.find(dir + "/");
      if (at != std::string::npos) {
        std::string name = line.substr(at + dir.size() + 1);
        if (const auto sp = name.find(' '); sp != std::string::npos) name.resize(sp);
        used.insert(name);
      }
    }
  }
  return used;
}

std::vector<std::string> ShmJanitor::clean() const {
  const std::set<std::string> in_use = shm_paths_in_use(dir_);
  std::vector<std::string> removed;
  for (const auto& name : fastdds_files(dir_)) {
    if (in_use.count(name)) continue;
    std::error_code ec;
    if (fs::remove(fs::path(dir_) / name, ec)) removed.push_back(name);
  }
  return removed;
}

}  // namespace nmg::launcher
