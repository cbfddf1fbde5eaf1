#pragma once
// The content of the samples as plain structs: the logic works on these, the
// DDS nodes convert them to and from the generated IDL types.
#include <cstdint>
#include <vector>

#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg::sim {

struct ClockData {
  Tick tick = 0;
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
  bool finished() const { return tick >= last_tick; }
};

struct MeasurementData {
  std::uint16_t ibr_id = 0;
  double p_w = 0, q_var = 0, v_peak_v = 0, omega_rad_s = 0, theta_rad = 0;
};

struct CommandData {
  std::uint16_t ibr_id = 0;
  double omega_rad_s = 0, v_peak_v = 0, delta_rad = 0;
};

// Another MG's islanded setpoints, passed on hop by hop (setpoints_from: consensus).
struct RelayedSetpointData {
  std::uint16_t mg_id = 0;
  double p_star_islanded_w = 0, q_star_islanded_var = 0, s_rated_va = 0;
};

struct ConsensusData {
  std::uint16_t ibr_id = 0;
  double omega_secondary_rad_s = 0, q_ratio = 0, theta_rad = 0;
  double omega_rad_s = 0;  // the sender's measured frequency when theta_rad was taken
  double p_star_islanded_w = 0, q_star_islanded_var = 0, s_rated_va = 0;
  std::vector<RelayedSetpointData> relayed;  // every other MG's the sender knows
};

struct SyncData {
  std::uint16_t ibr_id = 0;
  bool sync_local = false;
  bool sync = false;
  double theta_rad = 0, omega_rad_s = 0;  // PCC angle and frequency when sent
};

}  // namespace nmg::sim
