// A starved machine: two lockstep runs at once and a busy loop on every core.
// Lockstep waits for every answer, so a slow machine only makes a run slower:
// the outputs must be byte-identical to the in-process run's, and no process
// may be dropped (a drop would be an unscheduled one: a lease or a stall
// timeout that starvation ran out). Its own test executable (label
// `starvation`, run alone): the busy loops would slow every test beside it.
#include <gtest/gtest.h>

#include <csignal>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

const std::string kLossy = source_path("tests/integration/scenarios/lossy_7mg.yaml");
const std::vector<std::string> kRecorded = {"plant",  "agent1", "agent2", "agent3", "agent4", "agent5", "agent6",
                                            "agent7", "relay1", "relay2", "relay3", "relay4", "relay5", "relay6"};

// One busy-looping child per core, at the runs' own priority, until destroyed.
class CpuHog {
 public:
  explicit CpuHog(unsigned n) {
    for (unsigned i = 0; i < n; ++i) {
      const pid_t pid = fork();
      if (pid == 0) {
        volatile unsigned long spin = 0;
        while (true) spin = spin + 1;
      }
      if (pid > 0) pids_.push_back(pid);
    }
  }
  ~CpuHog() {
    for (pid_t p : pids_) kill(p, SIGKILL);
    for (pid_t p : pids_) waitpid(p, nullptr, 0);
  }
  CpuHog(const CpuHog&) = delete;
  CpuHog& operator=(const CpuHog&) = delete;
  std::size_t size() const { return pids_.size(); }

 private:
  std::vector<pid_t> pids_;
};

TEST(Starvation, TwoRunsAtOnceBesideABusyLoopPerCoreMatchTheQuietRunWithNoDrop) {
  const std::string ref = fresh_dir("starved_ref"), a = fresh_dir("starved_a"), b = fresh_dir("starved_b");
  ASSERT_EQ(run_nmg({"run", kLossy, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  const auto t0 = std::chrono::steady_clock::now();
  {
    const CpuHog hog(std::max(2u, std::thread::hardware_concurrency()));
    ASSERT_GE(hog.size(), 2u);
    NmgProcess pa({"run", kLossy, "--out", a, "--quiet"});
    NmgProcess pb({"run", kLossy, "--out", b, "--quiet"});
    const Finished fa = pa.wait(180s), fb = pb.wait(180s);
    ASSERT_EQ(fa.exit_code, 0) << fa.stderr_text;
    ASSERT_EQ(fb.exit_code, 0) << fb.stderr_text;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  for (const std::string& out : {a, b}) {
    SCOPED_TRACE(out);
    const auto summary = read_json(out + "/summary.json");
    EXPECT_TRUE(summary["completed"].get<bool>());
    EXPECT_TRUE(summary["processes_lost"].empty()) << summary.dump();
    EXPECT_TRUE(summary["reproducible"].get<bool>());
    for (const auto& e : event_rows(out)) EXPECT_NE(e.kind, "process_dropped") << e.detail;
    for (const auto& f : kRecorded) {
      EXPECT_EQ(first_difference(out + "/" + f + ".csv", ref + "/" + f + ".csv"), "") << f << ".csv";
    }
  }
  RecordProperty("starved_wall_s", std::to_string(wall));
  std::printf("two starved runs took %.1f s wall\n", wall);
}

}  // namespace
}  // namespace nmg::test
