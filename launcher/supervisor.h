#pragma once
// Child processes of a run: started in one process group, each dying with
// the launcher (PR_SET_PDEATHSIG), reaped without blocking, and ended with
// SIGTERM then SIGKILL so that none outlives the run.
#include <chrono>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

#include "nmg/core/process_id.h"

namespace nmg::launcher {

struct ChildExit {
  ProcessId who;
  int exit_code = 0;   // valid when !signaled
  int signal = 0;      // valid when signaled
  bool signaled = false;
  std::string describe() const;
};

// The last non-empty line of a child's log: a process that fails says why there
// (a bad security file: its name, docs/security.md).
std::string last_log_line(const std::string& log_path);

class Supervisor {
 public:
  Supervisor() = default;
  ~Supervisor();  // kills whatever is still running
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Starts `argv[0]` with the arguments; stdout/stderr go to log_path
  // (appended to: a restarted process continues its predecessor's log).
  // With `netns` (a file under /run/netns) the child enters that network
  // namespace before exec; one it cannot enter exits 127.
  pid_t spawn(ProcessId who, const std::vector<std::string>& argv, const std::string& log_path,
              bool append_log = false, const std::string& netns = "");

  // Reaps every child that exited since the last call.
  std::vector<ChildExit> reap();
  bool any_running() const;
  std::vector<ProcessId> running() const;
  std::vector<pid_t> running_pids() const;
  // The running process of `who`, else its newest one.
  std::optional<pid_t> pid_of(ProcessId who) const;

  // SIGTERM to all, SIGKILL to the ones still there after grace; reaps them all.
  std::vector<ChildExit> terminate_all(std::chrono::milliseconds grace);

 private:
  struct Child {
    ProcessId who;
    pid_t pid;
    bool running;
  };
  std::vector<Child> children_;
  pid_t group_ = 0;
};

}  // namespace nmg::launcher
