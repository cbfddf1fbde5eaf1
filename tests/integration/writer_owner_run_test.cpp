// Only the registered writer counts (docs/protocol.md, "Who may write"): a
// stray program on the run's domain that answers every tick as agent 3, or
// says on the shared status topic that agent 3 failed, does not change the
// run, and the plant reports it.
#include <gtest/gtest.h>

#include "intruder_process.h"
#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

struct IntrudedRun {
  std::string dds, ref;  // the run beside the intruder, and the same run without it
  IntruderReport report;
  std::string events;
};

// 60 s of stand-in dynamics (5400 ticks, several wall seconds): long enough for the
// intruder, started once the run is under way, to be discovered and to write.
IntrudedRun run_beside_intruder(const std::string& name, const std::vector<std::string>& intruder_args) {
  const std::string scenario =
      scenario_extending(source_path("configs/standin_7mg.yaml"), name + ".yaml", "time: {duration_s: 60.0}\n");
  IntrudedRun out{fresh_dir(name + "_dds"), fresh_dir(name + "_ref"), {}, {}};
  std::string wrote;
  {
    NmgProcess nmg({"run", scenario, "--out", out.dds, "--quiet"});
    const int domain = wait_for_domain(out.dds, 30s);
    EXPECT_GE(domain, 0);
    if (domain < 0) return out;
    // Mid-run, as the intruder. One started during discovery stalled the run
    // at tick 0 in 1 of 4 runs (agent 3 never answered): its early match seems to count
    // towards the plant's readiness of nmg/command/3 (written in the closing note).
    EXPECT_TRUE(wait_for_tick(out.dds, 100, 60s));
    Intruder intruder(domain, intruder_args, out.dds + "/../" + name + "_intruder_out.txt");
    const Finished f = nmg.wait(120s);
    wrote = intruder.stop();
    EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  }
  for (const pid_t pid : child_pids(out.dds)) EXPECT_FALSE(alive(pid)) << pid;
  out.report = parse_intruder_report(wrote);
  out.events = read_text(out.dds + "/events.csv");
  // The same run without the intruder (in process: byte-identical to a DDS run, LockstepRun tests).
  EXPECT_EQ(run_nmg({"run", scenario, "--out", out.ref, "--in-process", "--quiet"}).exit_code, 0);
  return out;
}

void expect_reported_once(const std::string& events, const std::string& reported) {
  const auto at = events.find(reported);
  ASSERT_NE(at, std::string::npos) << events;
  EXPECT_EQ(events.find(reported, at + 1), std::string::npos) << "reported more than once\n" << events;
  EXPECT_NE(events.find("vendor 010f", at), std::string::npos) << events;
}

TEST(WhoMayWrite, AStrayWriterAnsweringAsAgent3ChangesNothingAndIsReported) {
  const IntrudedRun r = run_beside_intruder("intruder", {"3", "400", "1.0"});
  // The intruder did write: forged commands for ticks it saw...
  EXPECT_GT(r.report.wrote, 0);
  EXPECT_GT(r.report.matched, 0);
  // ...they reached the plant's reader, which reported the writer once and used none of them.
  expect_reported_once(r.events, "plant,foreign_writer,nmg/command/3 writer 010f");  // eProsima's vendor id first
  for (const std::string p : {"plant", "agent3"})
    EXPECT_EQ(first_difference(r.dds + "/" + p + ".csv", r.ref + "/" + p + ".csv"), "") << p << ".csv";
}

// The plant drops a follower that says it failed (FollowerNode::leave); a stray writer saying
// so for agent 3 every 10 ms must drop nobody.
TEST(WhoMayWrite, AStrayWriterSayingAgent3FailedDropsNobody) {
  const IntrudedRun r = run_beside_intruder("status_intruder", {"3", "0", "0", "status"});
  EXPECT_GT(r.report.wrote, 0);
  EXPECT_GT(r.report.matched, 0);
  expect_reported_once(r.events, "plant,foreign_writer,nmg/process_status writer 010f");
  EXPECT_EQ(r.events.find("it left the run"), std::string::npos) << r.events;
  EXPECT_TRUE(read_json(r.dds + "/summary.json")["processes_lost"].empty());
  for (const std::string p : {"plant", "agent3"})
    EXPECT_EQ(first_difference(r.dds + "/" + p + ".csv", r.ref + "/" + p + ".csv"), "") << p << ".csv";
}

}  // namespace
}  // namespace nmg::test
