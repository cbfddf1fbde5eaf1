// The paper agent's setpoint hand-over at connection (paper Sec. IV): with the setpoints
// preloaded from the scenario, an IBR takes its participation share of its whole electrical
// cluster at once, also of MGs beyond its communication neighbours; learning them from
// consensus alone, it keeps its islanded setpoints until it knows every member.
#include <gtest/gtest.h>

#include <fstream>
#include <stdexcept>
#include <vector>

#include "nmg/control/paper_parameters.h"
#include "nmg/models/paper_agent.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::models {
namespace {

const std::string kScenario = std::string(NMG_SOURCE_DIR) + "/configs/ieee123_nmg7.yaml";

// Tick 100 (1.11 s, after the soft start) with breakers 13-18 (1) and 18-135 (3) closed:
// MG1, MG2 and MG3 form one cluster. IBR1's neighbours are IBR2 and IBR4; none has sent yet.
sim::AgentTickInput joined_input() {
  sim::AgentTickInput in;
  in.clock.tick = 100;
  in.clock.last_tick = 900;
  in.clock.live_agents = 0x7f;
  in.clock.breakers_closed = id_bit(1) | id_bit(3);
  in.measurement = {1, 4.0e5, 2.0e5, 391.9, 376.99, 0.0};
  in.consensus = {{2, true, std::nullopt}, {4, true, std::nullopt}};
  in.sync = {{2, true, std::nullopt}, {4, true, std::nullopt}};
  return in;
}

// The scenario's islanded setpoint of IBR `id`.
const IbrConfig& ibr(const Scenario& s, std::uint16_t id) {
  for (const IbrConfig& i : s.ibrs) if (i.id == id) return i;
  throw std::out_of_range("no IBR " + std::to_string(id));
}

TEST(PaperAgent, SetpointsFromTheScenarioGiveTheWholeClustersShareAtConnection) {
  const Scenario s = load_scenario(kScenario);  // the shipped file: setpoints_from: scenario
  PaperAgent agent(s, 1);
  agent.step(joined_input());
  const control::ClusterShare& share = agent.last_outputs().share;
  EXPECT_TRUE(share.complete);
  EXPECT_EQ(share.cluster_size, 3u);
  // Equal 1 MVA ratings: alpha = 1/3 of the three MGs' islanded P* and Q*.
  EXPECT_NEAR(share.alpha, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(share.p_star_w, (*ibr(s, 1).p_star_w + *ibr(s, 2).p_star_w + *ibr(s, 3).p_star_w) / 3.0, 1e-6);
  EXPECT_NEAR(share.q_star_var, (*ibr(s, 1).q_star_var + *ibr(s, 2).q_star_var + *ibr(s, 3).q_star_var) / 3.0, 1e-6);
}

TEST(PaperAgent, SetpointsFromConsensusAloneKeepTheIslandedOnesUntilEveryMemberIsKnown) {
  const std::string path = ::testing::TempDir() + "/consensus_setpoints.yaml";
  std::ofstream(path) << "extends: " << kScenario << "\nagents: {paper: {setpoints_from: consensus}}\n"
                      << "plant: {emt: {feeder: " << NMG_SOURCE_DIR << "/configs/ieee123/IEEE123Master.dss}}\n";
  const Scenario s = load_scenario(path);
  PaperAgent agent(s, 1);
  agent.step(joined_input());
  const control::ClusterShare& share = agent.last_outputs().share;
  EXPECT_FALSE(share.complete);
  EXPECT_NEAR(share.p_star_w, *ibr(s, 1).p_star_w, 1e-6);
  EXPECT_NEAR(share.q_star_var, *ibr(s, 1).q_star_var, 1e-6);
}

TEST(PaperAgent, SetpointsRelayedHopByHopCompleteTheClusterShareFromConsensusAlone) {
  const std::string path = ::testing::TempDir() + "/relayed_setpoints.yaml";
  std::ofstream(path) << "extends: " << kScenario << "\nagents: {paper: {setpoints_from: consensus}}\n"
                      << "plant: {emt: {feeder: " << NMG_SOURCE_DIR << "/configs/ieee123/IEEE123Master.dss}}\n";
  const Scenario s = load_scenario(path);
  // IBR 2 (a neighbour) sends its own setpoints and relays MG3's, two hops from IBR 1.
  sim::AgentTickInput in = joined_input();
  nmg::ConsensusData from2{.ibr_id = 2, .p_star_islanded_w = *ibr(s, 2).p_star_w,
                          .q_star_islanded_var = *ibr(s, 2).q_star_var, .s_rated_va = 1e6, .relayed = {}};
  from2.relayed.push_back({3, *ibr(s, 3).p_star_w, *ibr(s, 3).q_star_var, 1e6});
  in.consensus[0].latest = HeldSample<nmg::ConsensusData>{99, from2};
  PaperAgent agent(s, 1);
  const sim::AgentTickOutput out = agent.step(in);
  const control::ClusterShare& share = agent.last_outputs().share;
  EXPECT_TRUE(share.complete);
  EXPECT_NEAR(share.p_star_w, (*ibr(s, 1).p_star_w + *ibr(s, 2).p_star_w + *ibr(s, 3).p_star_w) / 3.0, 1e-6);
  // And it relays on what it learnt: MG2's and MG3's entries, not its own.
  ASSERT_EQ(out.consensus.relayed.size(), 2u);
  EXPECT_EQ(out.consensus.relayed[0].mg_id, 2);
  EXPECT_EQ(out.consensus.relayed[1].mg_id, 3);
  EXPECT_DOUBLE_EQ(out.consensus.relayed[1].p_star_islanded_w, *ibr(s, 3).p_star_w);
}

// IBR 1 with its MG joined to both neighbours' (breakers 1, 13-18, and 2,
// 13-152, closed: no phase term), at f* and V*: every Fig. 2 condition holds.
sim::AgentTickInput steady_input(Tick k, IdMask breakers_reset) {
  sim::AgentTickInput in = joined_input();
  in.clock.tick = k;
  in.clock.breakers_closed = id_bit(1) | id_bit(2);
  in.clock.breakers_reset = breakers_reset;
  in.measurement = {1, 4.0e5, 2.0e5, control::paper::kVStarPeakV, control::paper::kOmegaStarRadS, 0.0};
  return in;
}

// The dwell of 1 s counts from the first tick the conditions hold: it is
// served after ceil(1 s / 11.1 ms) = 91 more ticks.
constexpr int kDwellTicks = 91;

// Ticks of 11.1 ms until sync_local first rises, stepping from tick `from`.
int ticks_to_sync(PaperAgent& agent, Tick from, IdMask first_reset) {
  for (int n = 0; n < 200; ++n) {
    if (agent.step(steady_input(from + n, n == 0 ? first_reset : 0)).sync.sync_local) return n;
  }
  return -1;
}

TEST(PaperAgent, APlantOpeningOfItsOwnBreakerStartsTheSyncDwellOver) {
  const Scenario s = load_scenario(kScenario);
  PaperAgent agent(s, 1);
  ASSERT_EQ(ticks_to_sync(agent, 100, 0), kDwellTicks);
  EXPECT_EQ(ticks_to_sync(agent, 300, id_bit(1)), kDwellTicks);  // MG1's breaker 13-18 tripped: from scratch
}

TEST(PaperAgent, AnotherMicrogridsBreakerOpeningLeavesItsSyncAlone) {
  const Scenario s = load_scenario(kScenario);
  PaperAgent agent(s, 1);
  ASSERT_EQ(ticks_to_sync(agent, 100, 0), kDwellTicks);
  EXPECT_EQ(ticks_to_sync(agent, 300, id_bit(4)), 0);  // breaker 60-160 (MG4-MG5) is not MG1's
}

// The plausibility guard (agents.paper.plausibility_guard): IBR 1, joined to IBR 2 (breaker
// 13-18 closed), gets a working sample of IBR 2 at tick 100 and a wrong one (Omega past the
// frequency band plus 2 m S_rated, 20.85 rad/s) at tick 101.
std::vector<double> state_after_wrong_sample(const std::string& guard, double wrong_omega_secondary,
                                             std::vector<sim::LogicEvent>* events = nullptr) {
  const std::string path = ::testing::TempDir() + "/guard_" + guard + ".yaml";
  std::ofstream(path) << "extends: " << kScenario << "\nagents: {paper: {plausibility_guard: {enabled: " << guard
                      << "}}}\nplant: {emt: {feeder: " << NMG_SOURCE_DIR << "/configs/ieee123/IEEE123Master.dss}}\n";
  const Scenario s = load_scenario(path);
  PaperAgent agent(s, 1);
  const ConsensusData working{.ibr_id = 2, .omega_secondary_rad_s = 0.2, .q_ratio = 1.0, .theta_rad = 0.1,
                              .omega_rad_s = control::paper::kOmegaStarRadS, .p_star_islanded_w = 3.4e5,
                              .q_star_islanded_var = 1.9e5, .s_rated_va = 1e6};
  ConsensusData wrong = working;
  wrong.omega_secondary_rad_s = wrong_omega_secondary;
  for (Tick k : {100, 101, 102}) {
    sim::AgentTickInput in = joined_input();
    in.clock.tick = k;
    in.consensus[0].latest = HeldSample<ConsensusData>{k == 100 ? 99 : 100, k == 100 ? working : wrong};
    const sim::AgentTickOutput out = agent.step(in);
    if (!events) continue;
    for (const sim::LogicEvent& e : out.events)
      if (e.kind == "consensus_refused") events->push_back(e);
  }
  std::vector<double> state;
  agent.record_values(state);
  return state;
}

TEST(PaperAgent, TheGuardRefusesAnImplausibleSampleAndKeepsTheSendersLastWorkingOne) {
  std::vector<sim::LogicEvent> events;
  // 30 rad/s: refused, so IBR 1 goes on as if IBR 2's newest sample were the working one of
  // tick 99 (a second send of the working sample: the same state).
  const std::vector<double> refused = state_after_wrong_sample("true", 30.0, &events);
  EXPECT_EQ(refused, state_after_wrong_sample("true", 0.2));
  ASSERT_EQ(events.size(), 1u);  // once per sample, not per tick it stays the newest
  EXPECT_NE(events[0].detail.find("IBR 2's sample of tick 100: |Omega| 30 rad/s is past its bound 20.8"),
            std::string::npos)
      << events[0].detail;
  // Negative control: without the guard the same sample moves IBR 1's state.
  EXPECT_NE(state_after_wrong_sample("false", 30.0), state_after_wrong_sample("false", 0.2));
  // Inside the bounds the guard lets it through: it catches gross falsification only.
  EXPECT_EQ(state_after_wrong_sample("true", 20.0), state_after_wrong_sample("false", 20.0));
}

}  // namespace
}  // namespace nmg::models
