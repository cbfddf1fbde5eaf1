#include "intruder_process.h"

#include <csignal>
#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "nmg_process.h"

namespace nmg::test {

using namespace std::chrono_literals;

Intruder::Intruder(int domain, const std::vector<std::string>& args, const std::string& out_path)
    : out_path_(out_path) {
  std::vector<std::string> argv{NMG_INTRUDER, std::to_string(domain)};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (auto& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);
  pid_ = fork();
  if (pid_ == 0) {
    const int fd = open(out_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, STDOUT_FILENO);
    dup2(fd, STDERR_FILENO);
    execv(cargv[0], cargv.data());
    _exit(127);
  }
}

std::string Intruder::stop() {
  if (pid_ > 0) {
    kill(pid_, SIGTERM);
    for (int i = 0; i < 300 && waitpid(pid_, nullptr, WNOHANG) == 0; ++i) std::this_thread::sleep_for(10ms);
    if (kill(pid_, 0) == 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }
  return read_text(out_path_);
}

IntruderReport parse_intruder_report(const std::string& text) {
  IntruderReport r;
  if (std::sscanf(text.c_str(), "wrote %ld matched %ld read %ld", &r.wrote, &r.matched, &r.read) != 3) return {};
  return r;
}

int wait_for_domain(const std::string& out, std::chrono::seconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    try {
      if (std::filesystem::exists(out + "/processes.json")) return domain_of_running(out);
    } catch (const std::exception&) {
      // half written: try again
    }
    std::this_thread::sleep_for(5ms);
  }
  return -1;
}

}  // namespace nmg::test
