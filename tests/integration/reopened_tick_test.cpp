// An unscheduled drop is reproducible (docs/protocol.md, "Reopened ticks"):
// the plant drops a process while a tick is open, after others have answered
// the tick with it still live. They redo the tick, so the DDS run is the
// in-process run with that process killed by the schedule at the tick of the
// drop, read from the summary; killed a tick later it is not (the control).
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

constexpr double kPeriod_s = 0.0111;  // both cases' control period

// A scenario file and what the tests lay over it.
struct Case {
  std::string file, overrides;
};
// A 1.5 s lease so a wedged process goes sooner; `more` adds to the dds section.
std::string dds_section(const std::string& more = "") { return "dds: {lease_ms: 1500" + more + "}\n"; }
// The stand-in case, with the lost-agent policy that also changes the clock's breaker resets at the drop.
Case standin(const std::string& more_dds = "") {
  return {source_path("configs/standin_7mg.yaml"), "policies: {lost_agent: trip_breakers}\n" + dds_section(more_dds)};
}
// The paper's case, averaged inverters, 4 s (an absolute feeder path: the file is elsewhere).
Case paper() {
  const std::string feeder = source_path("configs/ieee123/IEEE123Master.dss");
  return {source_path("configs/ieee123_nmg7_averaged.yaml"),
          "plant: {emt: {feeder: " + feeder + "}}\ntime: {duration_s: 4.0}\n" + dds_section()};
}

// The case with `yaml` laid over it too, in the test folder.
std::string scenario(const Case& base, const std::string& name, const std::string& yaml) {
  return scenario_extending(base.file, name + ".yaml", base.overrides + yaml);
}

// The in-process run of `base` with `who` killed by the schedule from tick k on.
std::string in_process_with_kill(const Case& base, const std::string& name, const std::string& who, long k) {
  const std::string out = fresh_dir(name);
  const std::string at_s = std::to_string((static_cast<double>(k) - 0.5) * kPeriod_s);  // first tick at or after: k
  const Finished f = run_nmg({"run", scenario(base, name, "faults:\n  - {kill: " + who + ", at_s: " + at_s + "}\n"),
                              "--out", out, "--in-process", "--quiet", "--no-plots"});
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  return out;
}

// The complete lines of a file (a process ended without flushing may leave a partial last one).
std::string complete_lines(const std::string& path) {
  const std::string text = read_text(path);
  return text.substr(0, text.rfind('\n') + 1);
}

// The finished DDS run in `dds` dropped `who` once, for `reason`: it is the
// in-process run with `who` killed by the schedule at the drop's tick, which
// it returns; and not the run with the kill a tick later. If `who` rejoined,
// up to the tick of its rejoin (summary.json's unreproducible_from_tick).
long expect_same_as_a_scheduled_kill(const Case& base, const std::string& dds, const std::string& who,
                                     const std::string& reason) {
  const auto summary = read_json(dds + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  const bool rejoined = summary.value("unreproducible_cause", "") == "rejoin after a drop";
  EXPECT_TRUE(summary["reproducible"].get<bool>() || rejoined) << summary.value("unreproducible_cause", "");
  // Lines that count: the header and every tick before the rejoin.
  const std::size_t lines = rejoined ? summary["unreproducible_from_tick"].get<std::size_t>() + 1
                                     : std::numeric_limits<std::size_t>::max();
  const auto& drops = summary["unscheduled_drops"];
  EXPECT_EQ(drops.size(), 1u) << drops.dump();
  if (drops.size() != 1u) return -1;
  EXPECT_EQ(drops[0]["process"], who);
  EXPECT_EQ(drops[0]["reason"].get<std::string>().rfind(reason, 0), 0u) << drops[0]["reason"];
  const long k = drops[0]["tick"].get<long>();

  const std::string name = std::filesystem::path(dds).filename().string();
  const std::string same = in_process_with_kill(base, name + "_same", who, k);
  for (const std::string p : {"plant", "agent1", "agent2", "agent3", "agent4", "agent5", "agent6", "agent7", "relay1",
                              "relay2", "relay3", "relay4", "relay5", "relay6"}) {
    if (p == who) continue;
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", same + "/" + p + ".csv", lines), "") << p << ".csv";
  }
  // The dropped process may not have flushed its last rows: what it wrote up to
  // the drop is the start of the killed one's (header, ticks 0 to k - 1).
  std::string dropped = complete_lines(dds + "/" + who + ".csv");
  for (std::size_t at = 0, n = 0; at < dropped.size(); ++at) {
    if (dropped[at] == '\n' && ++n == static_cast<std::size_t>(k + 1)) dropped.resize(at + 1);
  }
  const std::string killed = read_text(same + "/" + who + ".csv");
  EXPECT_GT(dropped.size(), 0u);
  EXPECT_EQ(killed.compare(0, dropped.size(), dropped), 0);
  EXPECT_EQ(csv_rows(same + "/" + who + ".csv").size(), static_cast<std::size_t>(k + 1));

  // The control: the process killed a tick later is another run.
  const std::string later = in_process_with_kill(base, name + "_later", who, k + 1);
  EXPECT_NE(first_difference(dds + "/plant.csv", later + "/plant.csv", lines), "");
  EXPECT_NE(first_difference(dds + "/agent1.csv", later + "/agent1.csv", lines), "");
  return k;
}

// Wedged inside its handler of tick 150 (test hook): the lease runs out while the
// plant waits for it at 150, the others having answered 150 long before.
void expect_a_process_wedged_mid_tick_to_give_the_scheduled_kill(const Case& base, const std::string& name) {
  const std::string dds = fresh_dir(name);
  std::optional<NmgProcess> nmg;
  {
    const ScopedHooks hooks("hang:agent3@150");
    nmg.emplace(std::vector<std::string>{"run", scenario(base, name, ""), "--out", dds, "--quiet", "--no-plots"});
  }
  ASSERT_TRUE(wait_for_tick(dds, 100, 60s));
  const auto shm_files = shm_files_of(child_pids(dds));
  const Finished f = nmg->wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  EXPECT_EQ(expect_same_as_a_scheduled_kill(base, dds, "agent3", "DDS liveliness lost"), 150);  // the tick it wedged in
  // The others had answered tick 150 with agent 3 live: the redo is what the comparison checked.
  const std::string events = read_text(dds + "/events.csv");
  for (const std::string p : {"agent1", "agent2", "agent4", "relay1", "relay6"}) {
    EXPECT_NE(events.find(p + ",tick_redone,the plant reopened the tick at version 1"), std::string::npos) << p;
  }
  const int domain = read_json(dds + "/summary.json")["domain_id"].get<int>();
  EXPECT_EQ(left_behind(shm_files, domain), std::vector<std::string>{});
}

TEST(ReopenedTick, AProcessWedgedMidTickGivesTheRunWithItKilledByTheScheduleAtThatTick) {
  expect_a_process_wedged_mid_tick_to_give_the_scheduled_kill(standin(), "wedged_standin");
}

// The paper's controllers and the EMT plant: their state is copied and restored as the stand-in's.
TEST(ReopenedTick, TheSameWithThePapersControllersAndTheEmtPlant) {
  expect_a_process_wedged_mid_tick_to_give_the_scheduled_kill(paper(), "wedged_paper");
}

// Killed from outside at a tick the wall clock picks: the launcher's word drops it.
TEST(ReopenedTick, AProcessKilledAtAnyTickGivesTheRunWithItKilledByTheScheduleThere) {
  const std::string dds = fresh_dir("sigkill_dds");
  NmgProcess nmg({"run", scenario(standin(), "sigkill_dds", ""), "--out", dds, "--quiet", "--no-plots"});
  ASSERT_TRUE(wait_for_tick(dds, 150, 60s));
  const auto shm_files = shm_files_of(child_pids(dds));
  ASSERT_EQ(kill(pid_of(dds, "agent5"), SIGKILL), 0);
  const Finished f = nmg.wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  EXPECT_GE(expect_same_as_a_scheduled_kill(standin(), dds, "agent5", "launcher:"), 150);
  const int domain = read_json(dds + "/summary.json")["domain_id"].get<int>();
  EXPECT_EQ(left_behind(shm_files, domain), std::vector<std::string>{});
}

// Agent 2 does not write its consensus sample of tick 91 (test hook): at 92 its
// neighbours wait for it, and the stall timeout drops agent 2, which had
// answered 92 itself, so it redoes nothing but undoes its tick. It rejoins at
// a wall-clock tick; up to there the run is the scheduled kill's.
TEST(ReopenedTick, ASenderDroppedByTheStallTimeoutAfterItAnsweredGivesTheScheduledKillUntilItRejoins) {
  const Case base = standin(", stall_timeout_ms: 2000");
  const std::string dds = fresh_dir("stalled_dds");
  std::optional<NmgProcess> nmg;
  {
    const ScopedHooks hooks("lose_consensus:agent2@91");
    nmg.emplace(std::vector<std::string>{"run", scenario(base, "stalled_dds", ""), "--out", dds, "--quiet", "--no-plots"});
  }
  const Finished f = nmg->wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  EXPECT_EQ(expect_same_as_a_scheduled_kill(base, dds, "agent2", "a sample agent"), 92);
  EXPECT_NE(read_text(dds + "/events.csv").find("agent2,tick_redone"), std::string::npos);  // undone, then skipped
}

}  // namespace
}  // namespace nmg::test
