// Scheduled faults on the paper's case (averaged inverters): every kind over
// Fast DDS reproduces the in-process reference byte for byte, and each kind
// has the physical effect it should. The single-kind cases run in-process:
// the first test shows that is the same run.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>
#include <thread>

#include "nmg_process.h"

namespace nmg::test {
namespace {

using namespace std::chrono_literals;

// The averaged paper case with `yaml` laid over it (an absolute feeder path: the file is elsewhere).
std::string paper_with(const std::string& name, const std::string& yaml) {
  return scenario_extending(source_path("configs/ieee123_nmg7_averaged.yaml"), name + ".yaml",
                            "plant: {emt: {feeder: " + source_path("configs/ieee123/IEEE123Master.dss") + "}}\n" +
                                yaml);
}

nlohmann::json run_in_process(const std::string& name, const std::string& yaml) {
  const std::string out = fresh_dir(name);
  const Finished f = run_nmg({"run", paper_with(name, yaml), "--out", out, "--in-process", "--quiet"});
  EXPECT_EQ(f.exit_code, 0) << f.stderr_text;
  return read_json(out + "/summary.json");
}

double close_time(const nlohmann::json& s, int breaker) {
  const auto& t = s["breaker_close_time_s"][std::to_string(breaker)];
  return t.is_null() ? std::numeric_limits<double>::infinity() : t.get<double>();
}

// Every fault kind at once: a pause, a delay, a lossy link, a cut, a kill and a restart.
const std::string kEveryFault =
    "time: {duration_s: 8.0}\n"
    "faults:\n"
    "  - {pause: agent2, at_s: 2.0, until_s: 2.6}\n"
    "  - {delay: agent4, at_s: 3.0, until_s: 4.0, delay_ms: 200}\n"
    "  - {link: {from: 1, to: 2}, at_s: 1.0, until_s: 5.0, loss: 0.5, latency_ms: 30}\n"
    "  - {cut: {between: [5, 6]}, at_s: 4.0, until_s: 4.5}\n"
    "  - {kill: agent7, at_s: 5.5}\n"
    "  - {restart: agent7, at_s: 6.5}\n";

TEST(ScheduledFaults, EveryKindOverDdsReproducesTheInProcessRunExactly) {
  const std::string scenario = paper_with("every_fault", kEveryFault);
  const std::string dds = fresh_dir("every_fault_dds"), ref = fresh_dir("every_fault_ref");
  NmgProcess nmg({"run", scenario, "--out", dds, "--quiet"});
  // After the kill (tick 496; the restart is at 586): the killed agent's shared-memory files
  // must not outlive the run.
  ASSERT_TRUE(wait_for_tick(dds, 500, 120s));
  const auto shm_files = shm_files_of(child_pids(dds));
  const Finished f = nmg.wait(200s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  EXPECT_EQ(left_behind(shm_files, read_json(dds + "/summary.json")["domain_id"].get<int>()), std::vector<std::string>{});
  for (const pid_t pid : child_pids(dds)) EXPECT_FALSE(alive(pid)) << pid;
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string p : {"plant", "agent1", "agent2", "agent3", "agent4", "agent5", "agent6", "agent7", "relay1",
                              "relay2", "relay3", "relay4", "relay5", "relay6"}) {
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", ref + "/" + p + ".csv"), "") << p << ".csv";
  }
  const std::string events = read_text(dds + "/events.csv");
  for (const std::string e : {"agent2,paused,scheduled pause", "agent2,rejoined", "agent7,killed,scheduled kill",
                              "launcher,process_restarted,agent7", "plant,process_joined,agent7: back by the fault schedule",
                              "agent7,rejoined"}) {
    EXPECT_NE(events.find(e), std::string::npos) << e << "\n" << events;
  }
  // The restarted agent's file has its predecessor's rows, then its own from the restart tick.
  const auto rows = csv_rows(dds + "/agent7.csv");
  const auto first_tick_at = [](long long t_ns) { return (t_ns + 11'100'000 - 1) / 11'100'000; };
  const long long kill_tick = first_tick_at(5'500'000'000), restart_tick = first_tick_at(6'500'000'000);
  const long long last_tick = 720;  // 8 s; the last tick is recorded by the plant only
  EXPECT_EQ(static_cast<long long>(rows.size()), 1 + kill_tick + (last_tick - restart_tick));
  const auto summary = read_json(dds + "/summary.json");
  EXPECT_TRUE(summary["completed"].get<bool>());
  EXPECT_TRUE(summary["stable"].get<bool>());
  // The schedule's kill and pause are the scenario's, not unscheduled drops.
  EXPECT_TRUE(summary["reproducible"].get<bool>());
  EXPECT_TRUE(summary["unscheduled_drops"].empty()) << summary["unscheduled_drops"].dump();
  // Where the wall time went: start-up, ticks and shutdown add up to it.
  const auto& w = summary["run_wall_s"];
  EXPECT_NEAR(w["start_up"].get<double>() + w["ticks"].get<double>() + w["shutdown"].get<double>(),
              summary["wall_time_s"].get<double>(), 1e-6);
  EXPECT_GT(w["start_up"].get<double>(), 0.0);
  EXPECT_GT(w["ticks"].get<double>(), w["shutdown"].get<double>());
}

TEST(ScheduledFaults, AfterAnAgentDiesPostConnectionTheSurvivorsHold60HzAndShare) {
  // Every breaker is closed by 7.4 s; agent 3 dies at 8 s. With trip_breakers its MG is cut
  // off (breaker 3) and the six others share among themselves.
  const std::string out = fresh_dir("kill_post");
  const Finished f = run_nmg({"run", paper_with("kill_post", "faults: [{kill: agent3, at_s: 8.0}]\n"
                                                             "policies: {lost_agent: trip_breakers}"),
                              "--out", out, "--quiet"},
                             200s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  const auto s = read_json(out + "/summary.json");
  EXPECT_LE(s["freq_dev_hz_final"].get<double>(), 0.05);
  EXPECT_LE(s["p_share_error"].get<double>(), 0.05);
  EXPECT_TRUE(s["stable"].get<bool>());
  const std::string events = read_text(out + "/events.csv");
  EXPECT_NE(events.find("plant,breaker_tripped,breaker 3"), std::string::npos) << events;
  EXPECT_NE(events.find("plant,process_dropped,agent3: scheduled kill"), std::string::npos) << events;
}


// Issue 12's case: agent 3 is killed after every closing and restarted half
// a second later, with trip_breakers. Breaker 3 (18-135, MG2-MG3) trips and
// may close again only on a fresh sync of both its sides: after agent 3's
// IBR_SYNC rises anew (its dwell served after the restart) and after agent
// 2's, whose dwell the trip restarted. Before the fix it closed at the
// restart tick, 1.8 s before agent 3 was synchronized.
TEST(ScheduledFaults, ATrippedBreakerClosesAgainOnlyAfterAFreshSyncOfBothSides) {
  const std::string yaml =
      "time: {duration_s: 12.0}\n"
      "faults: [{kill: agent3, at_s: 8.0}, {restart: agent3, at_s: 8.5}]\n"
      "policies: {lost_agent: trip_breakers}";
  const std::string scenario = paper_with("trip_rejoin", yaml);
  const std::string dds = fresh_dir("trip_rejoin_dds"), ref = fresh_dir("trip_rejoin_ref");
  const Finished f = run_nmg({"run", scenario, "--out", dds, "--quiet"}, 200s);
  ASSERT_EQ(f.exit_code, 0) << f.stderr_text;
  ASSERT_EQ(run_nmg({"run", scenario, "--out", ref, "--in-process", "--quiet"}).exit_code, 0);
  for (const std::string p : {"plant", "agent2", "agent3", "relay3"}) {
    EXPECT_EQ(first_difference(dds + "/" + p + ".csv", ref + "/" + p + ".csv"), "") << p << ".csv";
  }
  for (const std::string& out : {dds, ref}) {
    const std::vector<EventRow> ev = event_rows(out);
    const double tripped = first_event(ev, "plant", "breaker_tripped", "breaker 3", 0.0);
    EXPECT_NEAR(tripped, 8.0, 0.0111) << out;
    const double agent3_synced = first_event(ev, "agent3", "sync_rose", "", 8.5);
    const double agent2_synced = first_event(ev, "agent2", "sync_rose", "", tripped);
    const double reclosed = first_event(ev, "plant", "breaker_closed", "breaker 3", tripped);
    ASSERT_LT(reclosed, 12.0) << out << ": breaker 3 never closed again";
    EXPECT_GE(agent3_synced, 8.5 + 1.0) << out;  // the 1 s dwell, served after the restart
    EXPECT_GT(reclosed, agent3_synced) << out;
    EXPECT_GT(reclosed, agent2_synced) << out;
    // Its relay reset at the trip and commanded the close anew.
    EXPECT_LT(first_event(ev, "relay3", "open_commanded", "breaker 3", tripped), reclosed) << out;
  }
}

TEST(ScheduledFaults, ABreakerWhoseRelayDiesWhileItIsOpenStaysOpen) {
  const std::string yaml =
      "time: {duration_s: 12.0}\n"
      "faults: [{kill: agent3, at_s: 8.0}, {kill: relay3, at_s: 8.2}, {restart: agent3, at_s: 8.5}]\n"
      "policies: {lost_agent: trip_breakers}";
  const std::string out = fresh_dir("trip_dead_relay");
  ASSERT_EQ(run_nmg({"run", paper_with("trip_dead_relay", yaml), "--out", out, "--in-process", "--quiet"}).exit_code, 0);
  const std::vector<EventRow> ev = event_rows(out);
  const double tripped = first_event(ev, "plant", "breaker_tripped", "breaker 3", 0.0);
  ASSERT_LT(tripped, 8.1);
  EXPECT_EQ(first_event(ev, "plant", "breaker_closed", "breaker 3", tripped), std::numeric_limits<double>::infinity());
  EXPECT_LT(first_event(ev, "agent3", "sync_rose", "", 8.5), 12.0);  // its side synchronized: only the relay is missing
}

TEST(ScheduledFaults, ABreakerWhoseSideLostItsAgentBeforeSyncNeverCloses) {
  const auto s = run_in_process("kill_pre", "faults: [{kill: agent7, at_s: 1.0}]");
  EXPECT_EQ(close_time(s, 6), std::numeric_limits<double>::infinity());  // 97-197, MG5-MG7: its relay has no fresh sync from IBR 7
  for (int b = 1; b <= 5; ++b) EXPECT_LT(close_time(s, b), 10.0) << "breaker " << b;
}

TEST(ScheduledFaults, ACutRelayLinkKeepsItsBreakerOpenUntilTheCutEnds) {
  // Without the cut, 18-135 (breaker 3) closes at 3.2 s (docs/results.md).
  const auto s = run_in_process("cut_relay", "faults: [{cut: {from: 2, to_relay: 3}, at_s: 0.5, until_s: 6.0}]");
  EXPECT_GE(close_time(s, 3), 6.0);
  EXPECT_LT(close_time(s, 3), 7.0);
}

TEST(ScheduledFaults, ADelayedAgentMakesItsBreakersCloseAtLeastTheDelayLater) {
  const auto base = run_in_process("delay_base", "seed: 1");
  const auto s = run_in_process("delay_agent3", "faults: [{delay: agent3, at_s: 2.0, until_s: 6.0, delay_ms: 300}]");
  // IBR 3's sync flag reaches relay 3 (18-135) 300 ms late, and so does everything it sends.
  EXPECT_GE(close_time(s, 3), close_time(base, 3) + 0.3);
  EXPECT_TRUE(s["stable"].get<bool>());
}

// Loss on the links alone, with eq. (7)'s b-term weighed by the IBRs' ratings
// (q_ratio_base: rated). With the published Q_i/Q_i* the b-term is about five
// times stronger and shares Q by moving voltages: at 10 % loss the cascade is
// slower, IBR 4's cluster settles 1.56 % below V*, outside Table I's 1 %, and
// breakers 13-18 and 13-152 stay open for the 20 s (docs/results.md). That is
// the scheme's voltage window, not the communication, which this test is about.
TEST(ScheduledFaults, ConsensusConvergesWithZeroToFiftyPercentLossOnEveryLink) {
  for (const double loss : {0.0, 0.1, 0.3, 0.5}) {
    const std::string name = "loss_" + std::to_string(static_cast<int>(loss * 100));
    const auto s = run_in_process(name, "time: {duration_s: 20.0}\nagents: {paper: {dapi: {q_ratio_base: rated}}}\n"
                                        "communication: {agent_link: {loss: " +
                                            std::to_string(loss) + "}, relay_link: {loss: " + std::to_string(loss) + "}}");
    ASSERT_FALSE(s["all_breakers_closed_time_s"].is_null()) << "loss " << loss;
    std::printf("loss %.0f %%: every breaker closed at %.2f s, p_share_error %.4f, freq_dev_hz_final %.5f\n",
                loss * 100, s["all_breakers_closed_time_s"].get<double>(), s["p_share_error"].get<double>(),
                s["freq_dev_hz_final"].get<double>());
    EXPECT_LE(s["freq_dev_hz_final"].get<double>(), 0.01) << "loss " << loss;
    EXPECT_LE(s["p_share_error"].get<double>(), 0.02) << "loss " << loss;
    EXPECT_TRUE(s["stable"].get<bool>()) << "loss " << loss;
  }
}

}  // namespace
}  // namespace nmg::test
