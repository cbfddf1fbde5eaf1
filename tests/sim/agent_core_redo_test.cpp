// Redoing a reopened tick (docs/protocol.md, "Reopened ticks"): an agent that
// handled tick k with agent 2 still live, then learns the plant dropped it at
// k, goes back to its saved state and handles k again; from then on it is the
// agent that saw agent 2 out at k from the start, sample for sample.
#include <gtest/gtest.h>

#include "one_mg_agent.h"

namespace nmg::sim {
namespace {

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
