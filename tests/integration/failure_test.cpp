// Processes that die or are stopped never hang a run nor outlive it.
#include <gtest/gtest.h>

#include <csignal>
#include <cstring>
#include <thread>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

// A run long enough to act on while it is going.
std::string long_scenario() {
  return scenario_variant(source_path("configs/standin_7mg.yaml"), "long_7mg.yaml", "duration_s: 6.0",
                          "duration_s: 30.0");
}

bool all_gone(const std::vector<pid_t>& pids, std::chrono::milliseconds within) {
  const auto deadline = std::chrono::steady_clock::now() + within;
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::none_of(pids.begin(), pids.end(), alive)) return true;
    std::this_thread::sleep_for(10ms);
  }
  return std::none_of(pids.begin(), pids.end(), alive);
}

TEST(Failures, SigkillOfOneAgentMidRunCompletesTheRunAndLogsTheLoss) {
  const std::string out = fresh_dir("kill_agent");
  const std::string scenario = scenario_variant(source_path("configs/standin_7mg.yaml"), "kill_7mg.yaml",
                                                "duration_s: 6.0", "duration_s: 8.0");
  NmgProcess nmg({"run", scenario, "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 150, 60s));
  const auto shm_files = shm_files_of(child_pids(out));
  ASSERT_EQ(kill(pid_of(out, "agent3"), SIGKILL), 0);
  const Finished f = nmg.wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  ASSERT_EQ(summary["processes_lost"].size(), 1u);
  EXPECT_EQ(summary["processes_lost"][0]["process"], "agent3");
  EXPECT_GT(summary["processes_lost"][0]["sim_time_s"].get<double>(), 1.0);
  const std::string events = read_text(out + "/events.csv");
  EXPECT_NE(events.find("launcher,process_lost,agent3 killed by signal 9"), std::string::npos) << events;
  // The launcher saw the exit at once (waitpid) and told the plant: the drop
  // is its word, not the slower liveliness lease or the stall timeout.
  EXPECT_NE(events.find("plant,process_dropped,agent3: launcher:"), std::string::npos) << events;
  // The plant kept recording to the end, and agent 3 is out of the clock's live set.
  const auto plant = csv_rows(out + "/plant.csv");
  EXPECT_EQ(static_cast<long>(plant.size()), summary["last_tick"].get<long>() + 2);
  EXPECT_TRUE(all_gone(child_pids(out), 100ms));
  // The killed agent could not delete its files; the launcher did.
  EXPECT_EQ(left_behind(shm_files, summary["domain_id"].get<int>()), std::vector<std::string>{});
}

// A paused process does not exit, so the launcher's waitpid sees nothing:
// only its DDS liveliness (MANUAL_BY_TOPIC heartbeats, lease 4 s) can tell.
// Resumed, it finds itself out of the run, asks to rejoin and is let back in.
TEST(Failures, APausedAgentPastItsLeaseIsDroppedAndRejoinsAfterResume) {
  const std::string out = fresh_dir("pause_agent");
  // 60 s (5400 ticks): after the drop the run goes on at full speed, and it
  // must outlast the pause left and the rejoin (at 1 ms a tick, 20 s did not).
  const std::string scenario = scenario_variant(source_path("configs/standin_7mg.yaml"), "pause_7mg.yaml",
                                                "duration_s: 6.0", "duration_s: 60.0");
  NmgProcess nmg({"run", scenario, "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 150, 60s));
  const auto shm_files = shm_files_of(child_pids(out));
  const pid_t agent = pid_of(out, "agent4");
  ASSERT_EQ(kill(agent, SIGSTOP), 0);
  std::this_thread::sleep_for(6s);  // past the 4 s lease
  ASSERT_EQ(kill(agent, SIGCONT), 0);
  const Finished f = nmg.wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const std::string events = read_text(out + "/events.csv");
  EXPECT_NE(events.find("plant,process_dropped,agent4: DDS liveliness lost"), std::string::npos) << events;
  EXPECT_NE(events.find("plant,process_joined,agent4: rejoined"), std::string::npos) << events;
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  // Back in the clock's live set at the end.
  const auto plant = csv_rows(out + "/plant.csv");
  const std::string last = plant.back();
  EXPECT_NE(last.find(",127,63"), std::string::npos) << last;  // live agents 1-7, relays 1-6
  EXPECT_TRUE(all_gone(child_pids(out), 3s));
  EXPECT_EQ(left_behind(shm_files, summary["domain_id"].get<int>()), std::vector<std::string>{});
}

// `nmg fault` from another shell: a killed agent is restarted on demand and rejoins.
TEST(Failures, AnAgentKilledAndRestartedOnDemandRejoinsTheRun) {
  const std::string out = fresh_dir("fault_on_demand");
  // 60 s (5400 ticks): the run must outlast the restart and the rejoin.
  const std::string scenario = scenario_variant(source_path("configs/standin_7mg.yaml"), "on_demand_7mg.yaml",
                                                "duration_s: 6.0", "duration_s: 60.0");
  NmgProcess nmg({"run", scenario, "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 150, 60s));
  auto shm_files = shm_files_of(child_pids(out));
  ASSERT_EQ(run_nmg({"fault", out, "kill", "agent3"}).exit_code, 0);
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(run_nmg({"fault", out, "restart", "agent3"}).exit_code, 0);
  // The replacement's own shared-memory files too, once it is in the run (60 s run: tick 5405).
  ASSERT_TRUE(wait_for_tick(out, 3000, 60s));
  for (const auto& f : shm_files_of(child_pids(out))) shm_files.insert(f);
  const Finished f = nmg.wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const std::string events = read_text(out + "/events.csv");
  for (const std::string e : {"launcher,process_lost,agent3 killed by signal 9", "launcher,process_restarted,agent3 (on demand; participant id 15)",
                              "plant,process_joined,agent3: rejoined", "agent3,rejoined"}) {
    EXPECT_NE(events.find(e), std::string::npos) << e << "\n" << events;
  }
  EXPECT_NE(csv_rows(out + "/plant.csv").back().find(",127,63"), std::string::npos);  // every agent live at the end
  EXPECT_TRUE(all_gone(child_pids(out), 3s));
  // The killed agent's files and the replacement's (of the domain's ports) are gone too.
  EXPECT_EQ(left_behind(shm_files, read_json(out + "/summary.json")["domain_id"].get<int>()), std::vector<std::string>{});
}

TEST(Failures, FaultOnDemandWithoutARunningRunIsBadInput) {
  const Finished f = run_nmg({"fault", fresh_dir("no_run"), "kill", "agent1"});
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.stderr_text.find("no run was started"), std::string::npos) << f.stderr_text;
}

// Ctrl-C (SIGINT) and SIGTERM alike.
class StopSignal : public ::testing::TestWithParam<int> {};

TEST_P(StopSignal, ToTheLauncherEndsEveryChildWithinTwoSecondsAndMarksResultsIncomplete) {
  const std::string out = fresh_dir(std::string("signal_launcher_") + sigabbrev_np(GetParam()));
  NmgProcess nmg({"run", long_scenario(), "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 100, 60s));
  const auto children = child_pids(out);
  const auto shm_files = shm_files_of(children);
  ASSERT_EQ(kill(nmg.pid(), GetParam()), 0);
  // The children must be gone within 2 s of the signal; the launcher itself then writes the
  // results stage (summary, merged time series), which on a loaded machine takes longer.
  EXPECT_TRUE(all_gone(children, 2s));
  const Finished f = nmg.wait(30s);
  EXPECT_EQ(f.exit_code, 1);
  const auto summary = read_json(out + "/summary.json");
  EXPECT_FALSE(summary["completed"].get<bool>());
  EXPECT_EQ(summary["incomplete_reason"], "interrupted by a signal");
  EXPECT_GT(csv_rows(out + "/plant.csv").size(), 100u);  // partial results were flushed
  EXPECT_EQ(left_behind(shm_files, summary["domain_id"].get<int>()), std::vector<std::string>{});
}

// The same in one process: the run stops at the next tick, its rows so far written.
TEST_P(StopSignal, ToAnInProcessRunEndsItAtTheNextTickAndMarksResultsIncomplete) {
  const std::string out = fresh_dir(std::string("signal_in_process_") + sigabbrev_np(GetParam()));
  // The averaged EMT case: the stand-in would finish in one process before the signal came.
  const std::string slow = scenario_extending(source_path("configs/ieee123_nmg7_averaged.yaml"), "long_averaged.yaml",
                                              "time: {duration_s: 60.0}");
  NmgProcess nmg({"run", slow, "--out", out, "--in-process", "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 100, 60s));
  ASSERT_EQ(kill(nmg.pid(), GetParam()), 0);
  const Finished f = nmg.wait(30s);
  EXPECT_EQ(f.exit_code, 1);
  const auto summary = read_json(out + "/summary.json");
  EXPECT_FALSE(summary["completed"].get<bool>());
  EXPECT_EQ(summary["incomplete_reason"], "interrupted by a signal");
  const auto rows = csv_rows(out + "/plant.csv").size();
  EXPECT_GT(rows, 100u);
  EXPECT_LT(rows, static_cast<std::size_t>(summary["last_tick"].get<long>()));
}

INSTANTIATE_TEST_SUITE_P(Failures, StopSignal, ::testing::Values(SIGINT, SIGTERM),
                         [](const ::testing::TestParamInfo<int>& p) { return std::string(sigabbrev_np(p.param)); });

TEST(Failures, SigkillOfTheLauncherLeavesNoOrphansAndNoStaleSharedMemory) {
  const std::string out = fresh_dir("sigkill_launcher");
  NmgProcess nmg({"run", long_scenario(), "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 100, 60s));
  const auto children = child_pids(out);
  const auto shm_files = shm_files_of(children);
  const int domain = domain_of_running(out);
  ASSERT_EQ(kill(nmg.pid(), SIGKILL), 0);
  nmg.wait(10s);
  // PR_SET_PDEATHSIG turns the launcher's death into SIGTERM for each child,
  // which then deletes its participant (and its shared memory) and exits.
  EXPECT_TRUE(all_gone(children, 3s));
  EXPECT_EQ(left_behind(shm_files, domain), std::vector<std::string>{});
}

}  // namespace
}  // namespace nmg::test
