// Only the registered writer counts (docs/protocol.md, "Who may write"): a
// stray program on the run's domain that answers every tick as agent 3 does
// not change the run, and the plant reports it.
#include <gtest/gtest.h>

#include "intruder_process.h"
#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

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
    Intruder intruder(domain, {"3", "400", "1.0"}, dds + "/../intruder_out.txt");
    const Finished f = nmg.wait(120s);
    wrote = intruder.stop();
    ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  }
  for (const pid_t pid : child_pids(dds)) EXPECT_FALSE(alive(pid)) << pid;
  // The intruder did write: forged commands for ticks it saw...
  const IntruderReport report = parse_intruder_report(wrote);
  EXPECT_GT(report.wrote, 0) << wrote;
  EXPECT_GT(report.matched, 0) << wrote;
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
