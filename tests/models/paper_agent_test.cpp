// The paper agent's setpoint hand-over at connection (paper Sec. IV): with the setpoints
// preloaded from the scenario, an IBR takes its participation share of its whole electrical
// cluster at once, also of MGs beyond its communication neighbours; learning them from
// consensus alone, it keeps its islanded setpoints until it knows every member.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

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

TEST(PaperAgent, SetpointsFromTheScenarioGiveTheWholeClustersShareAtConnection) {
  PaperAgent agent(load_scenario(kScenario), 1);  // the shipped file: setpoints_from: scenario
  agent.step(joined_input());
  const control::ClusterShare& share = agent.last_outputs().share;
  EXPECT_TRUE(share.complete);
  EXPECT_EQ(share.cluster_size, 3u);
  // Equal 1 MVA ratings: alpha = 1/3 of (400 + 360 + 755) kW and (200 + 180 + 470) kvar.
  EXPECT_NEAR(share.alpha, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(share.p_star_w, 1515.0e3 / 3.0, 1e-6);
  EXPECT_NEAR(share.q_star_var, 850.0e3 / 3.0, 1e-6);
}

TEST(PaperAgent, SetpointsFromConsensusAloneKeepTheIslandedOnesUntilEveryMemberIsKnown) {
  std::ifstream in(kScenario);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "setpoints_from: scenario";
  text.replace(text.find(from), from.size(), "setpoints_from: consensus");
  const std::string path = std::string(NMG_SOURCE_DIR) + "/configs/.test_consensus_setpoints.yaml";
  std::ofstream(path) << text;
  PaperAgent agent(load_scenario(path), 1);
  std::filesystem::remove(path);
  agent.step(joined_input());
  const control::ClusterShare& share = agent.last_outputs().share;
  EXPECT_FALSE(share.complete);
  EXPECT_NEAR(share.p_star_w, 400.0e3, 1e-6);
  EXPECT_NEAR(share.q_star_var, 200.0e3, 1e-6);
}

}  // namespace
}  // namespace nmg::models
