#include "domain_lock.h"

#include <fcntl.h>
#include <filesystem>
#include <stdexcept>
#include <sys/file.h>
#include <unistd.h>

namespace nmg::launcher {

namespace {
// Domain ids 1..232 (UDP port arithmetic of RTPS caps them at 232); 0 is
// left to other DDS applications that use the default.
constexpr int kFirstDomain = 1;
constexpr int kLastDomain = 232;

int try_lock_file(const std::string& path, int how) {
  // Read-only is enough for flock, and opens a lock file another user (root,
  // under its umask) made 0644: runs of different users share the domains.
  // No O_CLOEXEC: the children inherit the lock (domain_lock.h).
  const int fd = open(path.c_str(), O_RDONLY | O_CREAT, 0666);
  if (fd < 0) return -1;
  if (flock(fd, how | LOCK_NB) != 0) {
    close(fd);
    return -1;
  }
  return fd;
}
int try_lock(const std::string& dir, int id, int how = LOCK_EX) {
  return try_lock_file(dir + "/domain_" + std::to_string(id) + ".lock", how);
}
void make_lock_dir(const std::string& lock_dir) {
  std::filesystem::create_directories(lock_dir);
  std::filesystem::permissions(lock_dir, std::filesystem::perms::all, std::filesystem::perm_options::add);
}
}  // namespace

DomainLock DomainLock::acquire(std::optional<int> wanted, const std::string& lock_dir) {
  make_lock_dir(lock_dir);
  if (wanted) {
    const int fd = try_lock(lock_dir, *wanted);
    if (fd < 0) throw std::runtime_error("DDS domain " + std::to_string(*wanted) + " is in use by another run");
    return DomainLock(*wanted, fd);
  }
  const int span = kLastDomain - kFirstDomain + 1;
  const int start = static_cast<int>(getpid() % span);
  for (int k = 0; k < span; ++k) {
    const int id = kFirstDomain + (start + k) % span;
    const int fd = try_lock(lock_dir, id);
    if (fd >= 0) return DomainLock(id, fd);
  }
  throw std::runtime_error("no free DDS domain id: " + std::to_string(span) + " runs are already going");
}

DomainLock DomainLock::share(int id, const std::string& lock_dir) {
  make_lock_dir(lock_dir);
  const int fd = try_lock(lock_dir, id, LOCK_SH);
  if (fd < 0) throw std::runtime_error("DDS domain " + std::to_string(id) + " is in use by an `nmg run` on this machine");
  return DomainLock(id, fd);
}

DomainLock DomainLock::claim_process(int id, const std::string& process, const std::string& lock_dir) {
  make_lock_dir(lock_dir);
  const int fd = try_lock_file(lock_dir + "/domain_" + std::to_string(id) + "." + process + ".lock", LOCK_EX);
  if (fd < 0) {
    throw std::runtime_error(process + " of DDS domain " + std::to_string(id) +
                             " runs already in another `nmg node` on this machine");
  }
  return DomainLock(id, fd);
}

DomainLock::DomainLock(DomainLock&& o) noexcept : id_(o.id_), fd_(o.fd_) { o.fd_ = -1; }

DomainLock::~DomainLock() {
  if (fd_ >= 0) close(fd_);
}

}  // namespace nmg::launcher
