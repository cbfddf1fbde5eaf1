// Redoing a reopened tick (docs/protocol.md, "Reopened ticks"): an agent that
// handled tick k with agent 2 still live, then learns the plant dropped it at
// k, goes back to its saved state and handles k again; from then on it is the
// agent that saw agent 2 out at k from the start, sample for sample.
#include <gtest/gtest.h>

#include "nmg/core/link_model.h"
#include "nmg/sim/agent_core.h"
#include "nmg/sim/standin.h"

namespace nmg::sim {
namespace {

// Three IBRs in one MG, all communication neighbours; T_com = the control period.
Scenario one_mg() {
  Scenario s;
  s.time.control_period_ns = 10'000'000;
  s.time.duration_ns = 1'000'000'000;
  s.communication.t_com_ns = s.time.control_period_ns;
  s.microgrids.push_back({1, "MG1"});
  for (std::uint16_t i = 1; i <= 3; ++i) s.ibrs.push_back({i, "", 1, "", 1e6, std::nullopt, std::nullopt});
  s.communication.edges = {{1, 2}, {1, 3}, {2, 3}};
  return s;
}

ClockData clock_at(Tick k, IdMask live, std::uint32_t version = 0) {
  ClockData c;
  c.tick = k;
  c.version = version;
  c.live_agents = live;
  c.last_tick = 100;
  return c;
}

MeasurementData measurement_at(Tick k) { return {1, 1e5 + 100.0 * static_cast<double>(k), 0, kNominalVPeak, kNominalOmega, 0.01 * static_cast<double>(k)}; }

// What agents 2 and 3 send at tick s (their values only need to differ).
ConsensusData consensus_of(std::uint16_t id, Tick s, double bias = 0.0) {
  return ConsensusData{.ibr_id = id, .omega_secondary_rad_s = 0.1 * id + 0.01 * static_cast<double>(s) + bias,
                       .q_ratio = 0, .theta_rad = 0.02 * id, .omega_rad_s = kNominalOmega, .p_star_islanded_w = 0,
                       .q_star_islanded_var = 0, .s_rated_va = 1e6, .relayed = {}};
}

struct Agent1 {
  Scenario s = one_mg();
  Wiring w = make_wiring(s);
  LinkModel link = make_link_model(s);
  AgentCore core{s, w, link, 1, std::make_unique<StandinAgent>(s, 1)};
  void receive_tick(Tick t, IdMask senders, std::uint32_t version = 0, double bias = 0.0) {
    for (std::uint16_t j : {2, 3}) {
      if (!mask_has(senders, j)) continue;
      core.on_consensus(t, consensus_of(j, t, bias), version);
      core.on_sync(t, SyncData{j, true, true, 0, kNominalOmega}, version);
    }
  }
};

constexpr IdMask kAll = 0b111, kWithout2 = 0b101;

TEST(AgentCoreRedo, ATickRedoneAfterAReopeningIsTheTickHandledWithTheFinalLiveSet) {
  Agent1 redone, direct;
  for (Tick t = 0; t < 5; ++t) {
    for (Agent1* a : {&redone, &direct}) {
      ASSERT_TRUE(a->core.ready(clock_at(t, kAll)));
      a->core.handle(clock_at(t, kAll), measurement_at(t));
      a->receive_tick(t, kAll);
    }
  }
  // Tick 5: `redone` handles it first with agent 2 live, then agent 3's tick-5
  // sample (of the first version) arrives; the plant reopens 5 without agent 2.
  redone.core.save();
  const AgentPublish first = redone.core.handle(clock_at(5, kAll), measurement_at(5));
  redone.receive_tick(5, id_bit(3), 0, 1.0);
  redone.core.restore();
  const AgentPublish again = redone.core.handle(clock_at(5, kWithout2, 1), measurement_at(5));
  const AgentPublish once = direct.core.handle(clock_at(5, kWithout2, 1), measurement_at(5));
  EXPECT_NE(first.command.omega_rad_s, once.command.omega_rad_s);  // agent 2's sample mattered
  EXPECT_EQ(again.command.omega_rad_s, once.command.omega_rad_s);
  // Tick 6 needs agent 3's tick-5 sample in version 1: the kept version-0 one does not do.
  EXPECT_FALSE(redone.core.ready(clock_at(6, kWithout2)));
  redone.receive_tick(5, id_bit(3), 1);
  direct.receive_tick(5, id_bit(3), 1);
  ASSERT_TRUE(redone.core.ready(clock_at(6, kWithout2)));
  redone.core.settle();
  for (Tick t = 6; t < 10; ++t) {
    const AgentPublish a = redone.core.handle(clock_at(t, kWithout2), measurement_at(t));
    const AgentPublish b = direct.core.handle(clock_at(t, kWithout2), measurement_at(t));
    EXPECT_EQ(a.command.omega_rad_s, b.command.omega_rad_s) << t;
    ASSERT_TRUE(a.consensus && b.consensus);
    EXPECT_EQ(a.consensus->omega_secondary_rad_s, b.consensus->omega_secondary_rad_s) << t;
    redone.receive_tick(t, id_bit(3));
    direct.receive_tick(t, id_bit(3));
  }
}

}  // namespace
}  // namespace nmg::sim
