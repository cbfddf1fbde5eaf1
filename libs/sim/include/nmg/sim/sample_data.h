#pragma once
// The content of the samples as plain structs: the logic works on these, the
// DDS nodes convert them to and from the generated IDL types (nmg_dds).
#include <cstdint>
#include <vector>

#include "nmg/core/messages.h"
#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg::sim {

struct ClockData {
  Tick tick = 0;
  // 0, +1 each time the plant reopens the tick with a smaller live set (a
  // process dropped mid-tick): the followers redo the tick with the newest.
  std::uint32_t version = 0;
  IdMask live_agents = 0;
  IdMask live_relays = 0;
  IdMask breakers_closed = 0;
  // Breakers the plant opened, or holds open, on its own (a trip): their
  // relays reset the Fig. 4 latch and must answer open before a close counts.
  IdMask breakers_reset = 0;
  Tick last_tick = 0;
  bool aborted = false;  // the plant stopped the run before its end
  // 3 per breaker (id - 1), poles a, b, c: each pole's fundamental RMS current
  // over the cycle ending at t_k, A; empty from a model without currents.
  std::vector<double> breaker_current_rms_a;
  // 2 per breaker (id - 1), side a (mg_a's) then side b: the one-cycle voltage
  // magnitude a synchronizer matches, per unit of nominal (|V1| for three
  // poles); empty from a model without a circuit. Agents and relays get it.
  std::vector<double> breaker_side_v_pu;
  // 4 per breaker (id - 1): side a's V2/V1 (real, imaginary), then side b's;
  // empty from a model that does not measure it (a side with fewer than three poles reads 0).
  std::vector<double> breaker_side_unbalance;
  bool finished() const { return tick >= last_tick; }
};

// The per-IBR messages are core's (nmg/core/messages.h), one type shared with
// the control laws.

}  // namespace nmg::sim
