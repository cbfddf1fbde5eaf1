// The lockstep protocol end to end: 15 processes (launcher, plant, 7 agents,
// 6 relays) over Fast DDS.
#include <gtest/gtest.h>

#include <thread>

#include "nmg_process.h"

namespace nmg::test {
namespace {

const std::string kStandin = source_path("configs/standin_7mg.yaml");
const std::string kLossy = source_path("tests/integration/scenarios/lossy_7mg.yaml");
const std::vector<std::string> kRecorded = {"plant",  "agent1", "agent2", "agent3", "agent4", "agent5", "agent6",
                                            "agent7", "relay1", "relay2", "relay3", "relay4", "relay5", "relay6"};

void expect_same_outputs(const std::string& a, const std::string& b) {
  for (const auto& f : kRecorded) {
    EXPECT_EQ(read_text(a + "/" + f + ".csv"), read_text(b + "/" + f + ".csv")) << f << ".csv differs";
  }
}

// events.csv without its wall-time column (the third: nothing before it has a comma).
std::vector<std::string> events_without_wall_time(const std::string& out) {
  std::vector<std::string> rows;
  for (const std::string& row : csv_rows(out + "/events.csv")) {
    const std::size_t second = row.find(',', row.find(',') + 1), third = row.find(',', second + 1);
    rows.push_back(row.substr(0, second) + row.substr(third));
  }
  return rows;
}

TEST(LockstepRun, FifteenProcessesRunEveryTickToTheEnd) {
  const std::string out = fresh_dir("every_tick");
  NmgProcess nmg({"run", kStandin, "--out", out, "--quiet"});
  ASSERT_TRUE(wait_for_tick(out, 50, std::chrono::seconds(60)));
  const auto shm_files = shm_files_of(child_pids(out));
  const Finished f = nmg.wait(std::chrono::seconds(120));
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["processes_lost"].empty());
  const long last = summary["last_tick"].get<long>();
  ASSERT_GE(last, 500);
  // The plant records every tick 0..last; every agent and relay answered
  // every tick 0..last-1 (the last tick ends the run).
  const auto plant = csv_rows(out + "/plant.csv");
  ASSERT_EQ(static_cast<long>(plant.size()), last + 2);
  for (long k = 0; k <= last; ++k) {
    ASSERT_EQ(plant[static_cast<std::size_t>(k + 1)].substr(0, plant[static_cast<std::size_t>(k + 1)].find(',')),
              std::to_string(k));
  }
  for (const auto& f2 : kRecorded) {
    if (f2 == "plant") continue;
    const auto rows = csv_rows(out + "/" + f2 + ".csv");
    ASSERT_EQ(static_cast<long>(rows.size()), last + 1) << f2;
    for (long k = 0; k < last; ++k) {
      const auto& row = rows[static_cast<std::size_t>(k + 1)];
      ASSERT_EQ(row.substr(0, row.find(',')), std::to_string(k)) << f2;
    }
  }
  EXPECT_FALSE(shm_files.empty());  // the run did use shared memory...
  EXPECT_EQ(left_behind(shm_files, summary["domain_id"].get<int>()), std::vector<std::string>{});  // ...and left none
}

TEST(LockstepRun, SameSeedGivesByteIdenticalOutputsEqualToTheInProcessRun) {
  const std::string a = fresh_dir("seed1_a"), b = fresh_dir("seed1_b"), ref = fresh_dir("seed1_ref");
  ASSERT_EQ(run_nmg({"run", kLossy, "--out", a, "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_nmg({"run", kLossy, "--out", b, "--quiet"}).exit_code, 0);
  // The in-process run has no DDS and no scheduling at all: the same bytes
  // mean delivery order and timing never changed a result.
  ASSERT_EQ(run_nmg({"run", kLossy, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  expect_same_outputs(a, b);
  expect_same_outputs(a, ref);
  // The events too, in a canonical order within each tick, not arrival's.
  const auto events_a = events_without_wall_time(a);
  EXPECT_GT(events_a.size(), 20u);
  EXPECT_EQ(events_a, events_without_wall_time(b));
}

TEST(LockstepRun, ADifferentSeedWithLossGivesDifferentOutputs) {
  const std::string a = fresh_dir("seed_a"), c = fresh_dir("seed_c");
  const std::string seed2 = scenario_variant(kLossy, "lossy_seed2.yaml", "seed: 1", "seed: 2");
  ASSERT_EQ(run_nmg({"run", kLossy, "--out", a, "--quiet"}).exit_code, 0);
  ASSERT_EQ(run_nmg({"run", seed2, "--out", c, "--quiet"}).exit_code, 0);
  int differing = 0;
  for (const auto& f : kRecorded) differing += read_text(a + "/" + f + ".csv") != read_text(c + "/" + f + ".csv");
  EXPECT_GE(differing, 7) << "loss draws should change most agents' trajectories";
}

TEST(LockstepRun, TwoRunsAtOnceOnOneMachineDoNotInterfere) {
  const std::string a = fresh_dir("parallel_a"), b = fresh_dir("parallel_b"), ref = fresh_dir("parallel_ref");
  NmgProcess pa({"run", kLossy, "--out", a, "--quiet"});
  NmgProcess pb({"run", kLossy, "--out", b, "--quiet"});
  ASSERT_EQ(pa.wait(std::chrono::seconds(180)).exit_code, 0);
  ASSERT_EQ(pb.wait(std::chrono::seconds(180)).exit_code, 0);
  ASSERT_EQ(run_nmg({"run", kLossy, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  EXPECT_NE(read_json(a + "/summary.json")["domain_id"], read_json(b + "/summary.json")["domain_id"]);
  expect_same_outputs(a, ref);
  expect_same_outputs(b, ref);
}

}  // namespace
}  // namespace nmg::test

namespace nmg::test {
namespace {

// Real time: the plant paces ticks to the wall clock and does not wait.
TEST(RealtimeRun, IsPacedToTheWallClock) {
  const std::string out = fresh_dir("realtime");
  const std::string scenario = scenario_variant(kStandin, "realtime_7mg.yaml", "mode: lockstep", "mode: realtime");
  const Finished f = run_nmg({"run", scenario, "--out", out, "--quiet"});
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto summary = read_json(out + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_EQ(summary["mode"], "realtime");
  // The plant's own clock, from tick 0 to the last tick: 6 s simulated at
  // scale 1 must take 6 s of wall time, within the 10 % a loaded 2-core
  // machine may add (a lockstep run of this scenario takes about 1.5 s).
  const auto progress = read_json(out + "/progress.json");
  const double pace = progress["sim_time_s"].get<double>() / progress["wall_time_s"].get<double>();
  EXPECT_GT(pace, 0.9);
  EXPECT_LT(pace, 1.02);
}

}  // namespace
}  // namespace nmg::test
