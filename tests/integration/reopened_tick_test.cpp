// An unscheduled drop is reproducible (docs/protocol.md, "Reopened ticks"):
// agent 3 wedges inside its handler of tick 150 (test hook), its lease runs
// out, and the plant drops it while tick 150 is open, after the others have
// answered it with agent 3 still live. They redo the tick, so the DDS run is
// the in-process run with agent 3 killed by the schedule at the tick of the
// drop, read from the summary; at the next tick it is not (the control).
#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

constexpr double kPeriod_s = 0.0111;  // configs/standin_7mg.yaml
const std::vector<std::string> kSeries{"plant",  "agent1", "agent2", "agent4", "agent5", "agent6", "agent7",
                                       "relay1", "relay2", "relay3", "relay4", "relay5", "relay6"};

// The stand-in case with the lost-agent policy that also changes the clock's
// breaker resets at the drop; a 1.5 s lease so the drop comes sooner.
const std::string kOverrides = "policies: {lost_agent: trip_breakers}\ndds: {lease_ms: 1500}\n";

std::string scenario(const std::string& name, const std::string& yaml) {
  return scenario_extending(source_path("configs/standin_7mg.yaml"), name + ".yaml", kOverrides + yaml);
}

// The in-process run with `who` killed by the schedule from tick k on.
std::string in_process_with_kill(const std::string& name, const std::string& who, long k) {
  const std::string out = fresh_dir(name);
  const std::string at_s = std::to_string((static_cast<double>(k) - 0.5) * kPeriod_s);  // first tick at or after: k
  const Finished f = run_nmg(
      {"run", scenario(name, "faults:\n  - {kill: " + who + ", at_s: " + at_s + "}\n"), "--out", out, "--in-process",
       "--quiet", "--no-plots"});
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  return out;
}

// The complete lines of a file (a process ended without flushing may leave a partial last one).
std::string complete_lines(const std::string& path) {
  const std::string text = read_text(path);
  return text.substr(0, text.rfind('\n') + 1);
}

TEST(ReopenedTick, ADropMidTickGivesTheRunWithTheProcessKilledByTheScheduleAtThatTick) {
  const std::string dds = fresh_dir("reopened_tick_dds");
  std::optional<NmgProcess> nmg;
  {
    const ScopedHooks hooks("hang:agent3@150");
    nmg.emplace(std::vector<std::string>{"run", scenario("reopened_tick_dds", ""), "--out", dds, "--quiet", "--no-plots"});
  }
  ASSERT_TRUE(wait_for_tick(dds, 100, 60s));
  const auto shm_files = shm_files_of(child_pids(dds));
  const Finished f = nmg->wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto summary = read_json(dds + "/summary.json");
  ASSERT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["reproducible"].get<bool>()) << summary.value("unreproducible_cause", "");
  ASSERT_EQ(summary["unscheduled_drops"].size(), 1u) << summary["unscheduled_drops"].dump();
  const auto& drop = summary["unscheduled_drops"][0];
  EXPECT_EQ(drop["process"], "agent3");
  EXPECT_EQ(drop["reason"], "DDS liveliness lost");
  const long k = drop["tick"].get<long>();
  EXPECT_EQ(k, 150);  // the tick it wedged in
  // The others had answered tick 150 with agent 3 live: the redo is what the comparison checks.
  const std::string events = read_text(dds + "/events.csv");
  EXPECT_NE(events.find("tick_redone,the plant reopened the tick at version 1"), std::string::npos) << events;
  EXPECT_EQ(left_behind(shm_files, summary["domain_id"].get<int>()), std::vector<std::string>{});

  const std::string same = in_process_with_kill("reopened_tick_same", "agent3", k);
  for (const std::string& p : kSeries) {
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", same + "/" + p + ".csv"), "") << p << ".csv";
  }
  // Agent 3 never got to write its last rows: what it wrote is the start of the killed one's.
  const std::string wedged = complete_lines(dds + "/agent3.csv"), killed = read_text(same + "/agent3.csv");
  EXPECT_GT(wedged.size(), 0u);
  EXPECT_EQ(killed.compare(0, wedged.size(), wedged), 0);
  EXPECT_EQ(csv_rows(same + "/agent3.csv").size(), static_cast<std::size_t>(k + 1));  // header, ticks 0 to k - 1

  // The control: agent 3 killed a tick later is another run.
  const std::string later = in_process_with_kill("reopened_tick_later", "agent3", k + 1);
  EXPECT_NE(first_difference(dds + "/plant.csv", later + "/plant.csv"), "");
  EXPECT_NE(first_difference(dds + "/agent2.csv", later + "/agent2.csv"), "");
}

}  // namespace
}  // namespace nmg::test
