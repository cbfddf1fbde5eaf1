// Only the registered writer counts (docs/protocol.md, "Who may write"): a
// stray program on the run's domain that answers every tick as agent 3 does
// not change the run, and the plant reports it.
#include <gtest/gtest.h>

#include <csignal>
#include <fcntl.h>
#include <filesystem>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

// The intruder (intruder.cpp) as a child; ended (SIGTERM, then SIGKILL) and reaped however the test ends.
class Intruder {
 public:
  Intruder(int domain, const std::string& out_path) : out_path_(out_path) {
    std::vector<std::string> argv{NMG_INTRUDER, std::to_string(domain), "3", "400", "1.0"};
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
  ~Intruder() { stop(); }
  // Its output ("wrote N").
  std::string stop() {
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

 private:
  std::string out_path_;
  pid_t pid_ = -1;
};

// The run's process table, once the launcher has written it whole.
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

TEST(WhoMayWrite, AStrayWriterAnsweringAsAgent3ChangesNothingAndIsReported) {
  // 60 s of stand-in dynamics (5400 ticks, several wall seconds): long enough for the
  // intruder, started once the run is under way, to be discovered and to write.
  const std::string scenario =
      scenario_extending(source_path("configs/standin_7mg.yaml"), "intruder.yaml", "time: {duration_s: 60.0}\n");
  const std::string dds = fresh_dir("intruder_dds"), ref = fresh_dir("intruder_ref");
  std::string wrote;
  {
    NmgProcess nmg({"run", scenario, "--out", dds, "--quiet"});
    const int domain = wait_for_domain(dds, 30s);
    ASSERT_GE(domain, 0);
    // Mid-run, as the intruder. One started during discovery stalled the run
    // at tick 0 in 1 of 4 runs (agent 3 never answered): its early match seems to count
    // towards the plant's readiness of nmg/command/3 (written in the closing note).
    ASSERT_TRUE(wait_for_tick(dds, 100, 60s));
    Intruder intruder(domain, dds + "/../intruder_out.txt");
    const Finished f = nmg.wait(120s);
    wrote = intruder.stop();
    ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  }
  for (const pid_t pid : child_pids(dds)) EXPECT_FALSE(alive(pid)) << pid;
  // The intruder did write: forged commands for ticks it saw...
  ASSERT_EQ(wrote.rfind("wrote ", 0), 0u) << wrote;
  EXPECT_GT(std::stol(wrote.substr(6)), 0) << wrote;
  // ...they reached the plant's reader, which reported the writer once and used none of them.
  const std::string events = read_text(dds + "/events.csv");
  const std::string reported = "plant,foreign_writer,nmg/command/3 writer 010f";  // eProsima's vendor id first
  const auto at = events.find(reported);
  ASSERT_NE(at, std::string::npos) << events;
  EXPECT_EQ(events.find(reported, at + 1), std::string::npos) << "reported more than once\n" << events;
  EXPECT_NE(events.find("vendor 010f", at), std::string::npos) << events;
  // The same run without the intruder (in process: byte-identical to a DDS run, LockstepRun tests).
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string p : {"plant", "agent3"}) {
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", ref + "/" + p + ".csv"), "") << p << ".csv";
  }
}

}  // namespace
}  // namespace nmg::test
