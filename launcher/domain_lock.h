#pragma once
// A DDS domain id of the run's own: an exclusive lock file per id in a
// shared folder. The lock is held by the launcher and inherited by its
// children, so an id is free again only when the whole run is gone.
#include <optional>
#include <string>

namespace nmg::launcher {

class DomainLock {
 public:
  // Takes `wanted` if given (fails if in use), else the first free id from a
  // start that depends on the process id, so parallel runs spread out.
  static DomainLock acquire(std::optional<int> wanted, const std::string& lock_dir = "/tmp/nmg-domains");
  // `nmg node` (docs/deployment.md): a lock on `id` shared with the other
  // nodes of the run on this machine, so that no `nmg run` takes the id
  // while they live; fails while a `nmg run` holds it.
  static DomainLock share(int id, const std::string& lock_dir = "/tmp/nmg-domains");
  // `nmg node`: one process of the run per machine, exclusively (two nodes of "agent3" would
  // take the same participant id and write the same files); fails while another holds it.
  static DomainLock claim_process(int id, const std::string& process, const std::string& lock_dir = "/tmp/nmg-domains");
  ~DomainLock();
  DomainLock(DomainLock&& o) noexcept;
  DomainLock& operator=(DomainLock&&) = delete;
  DomainLock(const DomainLock&) = delete;

  int id() const { return id_; }

 private:
  DomainLock(int id, int fd) : id_(id), fd_(fd) {}
  int id_;
  int fd_;
};

}  // namespace nmg::launcher
