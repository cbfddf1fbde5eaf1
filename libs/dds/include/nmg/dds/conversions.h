#pragma once
// Between the generated IDL types and the plain structs the logic works on
// (nmg/core/messages.h, nmg/sim/sample_data.h): the one place they meet.
#include "nmg.h"
#include "nmg/core/messages.h"
#include "nmg/sim/sample_data.h"

namespace nmg::dds {

// The clock's fields, in a Clock or in the Measurement that carries it to an agent.
// The breaker currents travel only in the Clock (the relays' input), not to the agents;
// the breakers' side voltages in both.
template <class ClockFields>
sim::ClockData clock_from_msg(const ClockFields& m) {
  sim::ClockData d{m.header().tick(),  m.header().version(), m.live_agents(), m.live_relays(),
                   m.breakers_closed(), m.breakers_reset(),  m.last_tick(),   m.state() == msg::RUN_ABORTED,
                   {},                  m.breaker_side_v_pu(), m.breaker_side_unbalance()};
  if constexpr (requires { m.breaker_current_rms_a(); }) d.breaker_current_rms_a = m.breaker_current_rms_a();
  return d;
}
template <class ClockFields>
void clock_to_msg(const sim::ClockData& d, bool aborted, ClockFields& m) {
  m.state(aborted ? msg::RUN_ABORTED : d.finished() ? msg::RUN_FINISHED : msg::RUN_RUNNING);
  m.live_agents(d.live_agents);
  m.live_relays(d.live_relays);
  m.breakers_closed(d.breakers_closed);
  m.breakers_reset(d.breakers_reset);
  m.last_tick(d.last_tick);
  if constexpr (requires { m.breaker_current_rms_a(); }) m.breaker_current_rms_a(d.breaker_current_rms_a);
  m.breaker_side_v_pu(d.breaker_side_v_pu);
  m.breaker_side_unbalance(d.breaker_side_unbalance);
}

MeasurementData from_msg(const msg::Measurement& m);
void to_msg(const MeasurementData& d, msg::Measurement& m);

CommandData from_msg(const msg::Command& m);
void to_msg(const CommandData& d, msg::Command& m);

ConsensusData from_msg(const msg::Consensus& m);
void to_msg(const ConsensusData& d, msg::Consensus& m);

SyncData from_msg(const msg::SyncStatus& m);
void to_msg(const SyncData& d, msg::SyncStatus& m);

}  // namespace nmg::dds
