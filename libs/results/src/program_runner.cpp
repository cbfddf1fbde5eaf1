#include "nmg/results/program_runner.h"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace nmg::results {

namespace {

constexpr int kExecFailed = 127;

// In the child: only async-signal-safe calls until exec.
[[noreturn]] void exec_child(char* const* argv, const char* work_dir, int out_fd) {
  const int null_fd = open("/dev/null", O_RDONLY);
  if (null_fd < 0 || dup2(null_fd, STDIN_FILENO) < 0 || dup2(out_fd, STDOUT_FILENO) < 0 ||
      dup2(out_fd, STDERR_FILENO) < 0 || chdir(work_dir) != 0)
    _exit(kExecFailed);
  execv(argv[0], argv);
  _exit(kExecFailed);
}

std::string read_all(int fd) {
  std::string out;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n > 0) {
      out.append(buf, static_cast<std::size_t>(n));
    } else if (n == 0 || errno != EINTR) {
      return out;
    }
  }
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

ProgramResult run_program(const std::vector<std::string>& argv, const std::string& work_dir) {
  ProgramResult result;
  if (argv.empty() || access(argv[0].c_str(), X_OK) != 0) {
    result.output = (argv.empty() ? std::string("no program") : argv[0]) + ": not found or not executable";
    return result;
  }
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  int pipe_fds[2];
  if (pipe2(pipe_fds, O_CLOEXEC) != 0) {
    result.output = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  const pid_t pid = fork();
  if (pid == 0) exec_child(args.data(), work_dir.c_str(), pipe_fds[1]);
  close(pipe_fds[1]);
  if (pid < 0) {
    close(pipe_fds[0]);
    result.output = std::string("fork: ") + std::strerror(errno);
    return result;
  }
  result.output = read_all(pipe_fds[0]);
  close(pipe_fds[0]);
  result.exit_code = wait_exit_code(pid);
  result.started = result.exit_code != kExecFailed;
  return result;
}

}  // namespace nmg::results
