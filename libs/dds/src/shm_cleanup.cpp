#include "nmg/dds/shm_cleanup.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace nmg::dds {

namespace fs = std::filesystem;

namespace {

void add_held_by(const fs::path& proc, const std::string& dir, std::set<std::string>& used) {
  std::error_code ec;
  for (const auto& fd : fs::directory_iterator(proc / "fd", ec)) {
    std::error_code link_ec;
    const fs::path target = fs::read_symlink(fd.path(), link_ec);
    if (!link_ec && target.string().rfind(dir + "/", 0) == 0) used.insert(target.filename().string());
  }
  std::ifstream maps(proc / "maps");
  std::string line;
  while (std::getline(maps, line)) {
    const auto at = line.find(dir + "/");
    if (at == std::string::npos) continue;
    std::string name = line.substr(at + dir.size() + 1);
    if (const auto sp = name.find(' '); sp != std::string::npos) name.resize(sp);
    used.insert(name);
  }
}

}  // namespace

bool is_fastdds_shm_file(const std::string& name) {
  return name.rfind("fastrtps_", 0) == 0 || name.rfind("fast_datasharing_", 0) == 0 || name.rfind("sem.fastrtps_", 0) == 0;
}

bool is_domain_port_file(const std::string& name, int domain_id) {
  const auto at = name.find("fastrtps_port");
  if (at == std::string::npos || !is_fastdds_shm_file(name)) return false;
  const int port = std::atoi(name.c_str() + at + 13);
  const int first = 7400 + 250 * domain_id;
  return port >= first && port < first + 250;
}

std::set<std::string> shm_paths_in_use(const std::string& dir, const std::vector<pid_t>& pids) {
  std::set<std::string> used;
  if (!pids.empty()) {
    for (pid_t pid : pids) add_held_by(fs::path("/proc") / std::to_string(pid), dir, used);
    return used;
  }
  std::error_code ec;
  for (const auto& proc : fs::directory_iterator("/proc", ec)) {
    const std::string pid = proc.path().filename().string();
    if (pid.find_first_not_of("0123456789") == std::string::npos) add_held_by(proc.path(), dir, used);
  }
  return used;
}

void ShmJanitor::observe(const std::vector<pid_t>& pids) {
  if (pids.empty()) return;
  for (const auto& name : shm_paths_in_use(dir_, pids)) {
    if (is_fastdds_shm_file(name)) seen_.insert(name);
  }
}

std::vector<std::string> ShmJanitor::clean() const {
  // Candidates first, holders second: a file created after the scan of
  // holders is never a candidate.
  std::set<std::string> candidates;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const std::string name = e.path().filename().string();
    if (seen_.count(name) || is_domain_port_file(name, domain_id_)) candidates.insert(name);
  }
  const std::set<std::string> in_use = shm_paths_in_use(dir_);
  std::vector<std::string> removed;
  for (const auto& name : candidates) {
    if (in_use.count(name)) continue;
    std::error_code rm_ec;
    if (fs::remove(fs::path(dir_) / name, rm_ec)) removed.push_back(name);
  }
  return removed;
}

}  // namespace nmg::dds
