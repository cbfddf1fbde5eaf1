#pragma once
// Agent 1 of three stand-in IBRs in one MG, all communication neighbours, fed
// by hand: for the tests of redoing a reopened tick.
#include "nmg/core/link_model.h"
#include "nmg/sim/agent_core.h"
#include "nmg/sim/standin.h"

namespace nmg::sim {

// Three IBRs in one MG, all communication neighbours; T_com = the control period.
inline Scenario one_mg() {
  Scenario s;
  s.time.control_period_ns = 10'000'000;
  s.time.duration_ns = 1'000'000'000;
  s.communication.t_com_ns = s.time.control_period_ns;
  s.microgrids.push_back({1, "MG1"});
  for (std::uint16_t i = 1; i <= 3; ++i) s.ibrs.push_back({i, "", 1, "", 1e6, std::nullopt, std::nullopt});
  s.communication.edges = {{1, 2}, {1, 3}, {2, 3}};
  return s;
}

inline ClockData clock_at(Tick k, IdMask live, std::uint32_t version = 0) {
  ClockData c;
  c.tick = k;
  c.version = version;
  c.live_agents = live;
  c.last_tick = 100;
  return c;
}

inline MeasurementData measurement_at(Tick k) {
  return {1, 1e5 + 100.0 * static_cast<double>(k), 0, kNominalVPeak, kNominalOmega, 0.01 * static_cast<double>(k)};
}

// What agents 2 and 3 send at tick s (their values only need to differ).
inline ConsensusData consensus_of(std::uint16_t id, Tick s, double bias = 0.0) {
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

}  // namespace nmg::sim
