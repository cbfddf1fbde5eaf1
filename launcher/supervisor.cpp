#include "supervisor.h"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sched.h>
#include <stdexcept>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace nmg::launcher {

std::string ChildExit::describe() const {
  return to_string(who) + (signaled ? " killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")"
                                    : " exited with code " + std::to_string(exit_code));
}

std::string last_log_line(const std::string& log_path) {
  std::ifstream in(log_path);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

Supervisor::~Supervisor() {
  if (any_running()) terminate_all(std::chrono::milliseconds(500));
}

pid_t Supervisor::spawn(ProcessId who, const std::vector<std::string>& argv, const std::string& log_path,
                        bool append_log, const std::string& netns) {
  std::vector<char*> cargv;
  for (const auto& a : argv) cargv.push_back(const_cast<char*>(a.c_str()));
  cargv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    // Child: own process group shared by the run, die with the launcher.
    setpgid(0, group_);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | (append_log ? O_APPEND : O_TRUNC), 0644);
    if (fd >= 0) {
      dup2(fd, STDOUT_FILENO);
      dup2(fd, STDERR_FILENO);
      close(fd);
    }
    const int null_in = open("/dev/null", O_RDONLY);
    if (null_in >= 0) dup2(null_in, STDIN_FILENO);
    if (!netns.empty()) {
      const int ns = open(netns.c_str(), O_RDONLY | O_CLOEXEC);
      if (ns < 0 || setns(ns, CLONE_NEWNET) != 0) {
        // write(2), not stdio: the launcher may have other threads, whose locks the child does not own.
        const char why[] = "cannot enter the test host's network namespace\n";
        [[maybe_unused]] const ssize_t n = write(STDERR_FILENO, why, sizeof why - 1);
        _exit(127);
      }
      close(ns);
    }
    execv(cargv[0], cargv.data());
    _exit(127);
  }
  setpgid(pid, group_);  // also from the parent, so there is no window
  if (group_ == 0) group_ = pid;
  children_.push_back({who, pid, true});
  return pid;
}

std::vector<ChildExit> Supervisor::reap() {
  std::vector<ChildExit> out;
  for (auto& c : children_) {
    if (!c.running) continue;
    int status = 0;
    const pid_t r = waitpid(c.pid, &status, WNOHANG);
    if (r != c.pid) continue;
    c.running = false;
    ChildExit e{c.who};
    if (WIFSIGNALED(status)) {
      e.signaled = true;
      e.signal = WTERMSIG(status);
    } else {
      e.exit_code = WEXITSTATUS(status);
    }
    out.push_back(e);
  }
  return out;
}

bool Supervisor::any_running() const {
  for (const auto& c : children_) {
    if (c.running) return true;
  }
  return false;
}

std::vector<ProcessId> Supervisor::running() const {
  std::vector<ProcessId> out;
  for (const auto& c : children_) {
    if (c.running) out.push_back(c.who);
  }
  return out;
}

std::vector<pid_t> Supervisor::running_pids() const {
  std::vector<pid_t> out;
  for (const auto& c : children_) {
    if (c.running) out.push_back(c.pid);
  }
  return out;
}

std::optional<pid_t> Supervisor::pid_of(ProcessId who) const {
  std::optional<pid_t> last;  // a restarted process has several: the running one, else the newest
  for (const auto& c : children_) {
    if (c.who == who && c.running) return c.pid;
    if (c.who == who) last = c.pid;
  }
  return last;
}

std::vector<ChildExit> Supervisor::terminate_all(std::chrono::milliseconds grace) {
  std::vector<ChildExit> out = reap();
  for (const auto& c : children_) {
    if (c.running) kill(c.pid, SIGTERM);
  }
  const auto deadline = std::chrono::steady_clock::now() + grace;
  while (any_running() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    auto more = reap();
    out.insert(out.end(), more.begin(), more.end());
  }
  for (const auto& c : children_) {
    if (c.running) kill(c.pid, SIGKILL);
  }
  while (any_running()) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    auto more = reap();
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

}  // namespace nmg::launcher
