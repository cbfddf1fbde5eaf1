// Processes that stay alive but stop helping the run: one wedged inside its
// tick handler, one whose sample is lost below the link model. The test hooks
// (NMG_TEST_HOOKS, docs/faults.md) plant the fault inside the process.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

std::vector<EventRow> events_of(const std::vector<EventRow>& rows, const std::string& source, const std::string& kind) {
  std::vector<EventRow> out;
  for (const auto& e : rows) {
    if (e.source == source && e.kind == kind) out.push_back(e);
  }
  return out;
}

// Its heartbeat thread still runs, but beats only while the tick handler makes
// progress (liveness.h), so the lease (4 s by default) runs out as for a
// stopped process, long before the 20 s stall timeout.
TEST(StuckProcess, AFollowerWedgedInsideItsTickHandlerIsDroppedWithinALeaseAndTheRunCompletes) {
  const std::string out = fresh_dir("wedged_agent");
  std::optional<NmgProcess> nmg;
  {
    const ScopedHooks hooks("hang:agent3@150");
    nmg.emplace(std::vector<std::string>{"run", source_path("configs/standin_7mg.yaml"), "--out", out, "--quiet"});
  }
  ASSERT_TRUE(wait_for_tick(out, 100, 60s));
  const auto shm_files = shm_files_of(child_pids(out));
  const Finished f = nmg->wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  const auto rows = event_rows(out);
  const auto hang = events_of(rows, "agent3", "test_hang");
  const auto dropped = events_of(rows, "plant", "process_dropped");
  ASSERT_EQ(hang.size(), 1u);
  ASSERT_EQ(dropped.size(), 1u) << read_text(out + "/events.csv");
  EXPECT_EQ(dropped[0].detail, "agent3: DDS liveliness lost");
  EXPECT_DOUBLE_EQ(dropped[0].t_s, hang[0].t_s);  // at the tick it hung in
  // A drop by wall-clock lease reopens its tick: the run is the one with agent 3 killed
  // by the schedule at 150 (reopened_tick_test.cpp compares them).
  EXPECT_TRUE(summary["reproducible"].get<bool>());
  ASSERT_EQ(summary["unscheduled_drops"].size(), 1u);
  EXPECT_EQ(summary["unscheduled_drops"][0]["tick"].get<long>(), 150);
  // Within a lease (4 s) and a heartbeat period (0.25 s) of the hang, and by the lease, not sooner.
  const double after = dropped[0].wall_s - hang[0].wall_s;
  EXPECT_GT(after, 3.7);
  EXPECT_LT(after, 4.25 + 0.5) << "0.5 s for the plant's housekeeping and a loaded machine";
  // Every tick to the end, the others answering; agent 3 out of the clock from its hang on.
  const auto plant = csv_rows(out + "/plant.csv");
  EXPECT_EQ(static_cast<long>(plant.size()), summary["last_tick"].get<long>() + 2);
  EXPECT_TRUE(plant.back().ends_with(",123,63")) << plant.back();  // live agents 1, 2, 4-7
  // It never exits by itself: the launcher ends it with the run (docs/faults.md).
  ASSERT_EQ(summary["processes_lost"].size(), 1u);
  EXPECT_EQ(summary["processes_lost"][0]["process"], "agent3");
  EXPECT_EQ(left_behind(shm_files, summary["domain_id"].get<int>()), std::vector<std::string>{});
}

// Agent 2 does not write its consensus sample of tick 91 (T_com = 1 s). Its
// neighbours wait for it at tick 92; agent 2 itself answered 92. The stall
// timeout drops agent 2, the sender that owes the sample, not its waiting
// neighbours, which then go on; agent 2 rejoins.
TEST(StuckProcess, AStallOnALostSampleIsBlamedOnItsSenderNotOnTheReceiversWaitingForIt) {
  const std::string out = fresh_dir("lost_sample");
  const std::string scenario = scenario_extending(source_path("configs/standin_7mg.yaml"), "lost_sample.yaml",
                                                  "dds: {stall_timeout_ms: 3000}\n");
  std::optional<NmgProcess> nmg;
  {
    const ScopedHooks hooks("lose_consensus:agent2@91");
    nmg.emplace(std::vector<std::string>{"run", scenario, "--out", out, "--quiet"});
  }
  const Finished f = nmg->wait(120s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["processes_lost"].empty()) << summary.dump();
  const auto rows = event_rows(out);
  const auto dropped = events_of(rows, "plant", "process_dropped");
  ASSERT_EQ(dropped.size(), 1u) << read_text(out + "/events.csv");
  EXPECT_EQ(dropped[0].detail.rfind("agent2: a sample agent", 0), 0u) << dropped[0].detail;
  EXPECT_NE(dropped[0].detail.find("never came"), std::string::npos) << dropped[0].detail;
  EXPECT_NEAR(dropped[0].t_s, 92 * 0.0111, 1e-9);
  // The drop is reproducible; the rejoin comes at whatever tick the request reaches the plant.
  ASSERT_EQ(summary["unscheduled_drops"].size(), 1u);
  EXPECT_EQ(summary["unscheduled_drops"][0]["tick"].get<long>(), 92);
  const double rejoined_s = first_event(rows, "plant", "process_joined", "agent2: rejoined", 0.0);
  EXPECT_LT(rejoined_s, 6.0);
  EXPECT_FALSE(summary["reproducible"].get<bool>());
  EXPECT_NEAR(summary["unreproducible_from_s"].get<double>(), rejoined_s, 1e-9);
  EXPECT_EQ(summary["unreproducible_cause"], "rejoin after a drop");
  EXPECT_TRUE(csv_rows(out + "/plant.csv").back().ends_with(",127,63"));  // all back at the end
}

}  // namespace
}  // namespace nmg::test
