#pragma once
// Fast DDS leaves its shared-memory files in /dev/shm when a participant is
// killed (brief section 6), and `fastdds shm clean` leaves the port files.
// The janitor of a run removes only that run's files: the ones its children
// were seen holding during the run, and the port files of its own DDS
// domain, each only if no live process holds it. Another run's files are
// never candidates.
#include <set>
#include <string>
#include <sys/types.h>
#include <vector>

namespace nmg::dds {

class ShmJanitor {
 public:
  explicit ShmJanitor(int domain_id, std::string dir = "/dev/shm") : domain_id_(domain_id), dir_(std::move(dir)) {}
  // Remembers the files these processes hold now (call it now and then).
  void observe(const std::vector<pid_t>& pids);
  // Removes this run's files that no live process holds; returns their names.
  std::vector<std::string> clean() const;

 private:
  int domain_id_;
  std::string dir_;
  std::set<std::string> seen_;
};

bool is_fastdds_shm_file(const std::string& name);
// True for a Fast DDS port file (or its lock or semaphore) of the domain's
// RTPS port range, 7400 + 250 d + [0, 250).
bool is_domain_port_file(const std::string& name, int domain_id);
// The /dev/shm names the processes hold (open or mapped); every process when pids is empty.
std::set<std::string> shm_paths_in_use(const std::string& dir, const std::vector<pid_t>& pids = {});

}  // namespace nmg::dds
