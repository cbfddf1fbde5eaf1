#pragma once
// The content of the per-IBR samples as plain structs: one type per message,
// shared by the transport-free cores (nmg_sim), the control laws (nmg_control)
// and the models between them. The DDS types generated from idl/nmg.idl exist
// only at the transport edge, and libs/dds/src/conversions.cpp is the one place
// that converts between the two. Field names and units are the IDL's (see the
// comments there); the header (sequence number, tick) is the transport's.
//
// Here, in the lowest library, because the cores and the control laws both use
// them and neither may depend on the other.
#include <cstdint>
#include <vector>

namespace nmg {

// plant -> agent i, every tick (without the clock fields it also carries).
struct MeasurementData {
  std::uint16_t ibr_id = 0;
  double p_w = 0;          // low-pass filtered active power
  double q_var = 0;        // low-pass filtered reactive power
  double v_peak_v = 0;     // PCC voltage magnitude, peak phase
  double omega_rad_s = 0;  // PCC angular frequency
  double theta_rad = 0;    // PCC angle against the nominal-frequency reference
};

// agent i -> plant, every tick.
struct CommandData {
  std::uint16_t ibr_id = 0;
  double omega_rad_s = 0, v_peak_v = 0, delta_rad = 0;
  // Negative-sequence reference at the PCC as V2/V1 (tie unbalance matching); 0: none.
  double unbalance_re = 0, unbalance_im = 0;
};

// Another MG's islanded setpoints, passed on hop by hop (setpoints_from: consensus).
struct RelayedSetpointData {
  std::uint16_t mg_id = 0;
  double p_star_islanded_w = 0, q_star_islanded_var = 0, s_rated_va = 0;
};

// agent i -> neighbour agents, every T_com.
struct ConsensusData {
  std::uint16_t ibr_id = 0;             // the sender's IBR id
  double omega_secondary_rad_s = 0;     // DAPI frequency variable Omega_i (eq. 6)
  double q_ratio = 0;                   // Q_i / Q_i* (eq. 7)
  double theta_rad = 0;                 // PCC angle when sent (eq. 8)
  double omega_rad_s = 0;               // PCC frequency when theta_rad was taken (brings it to now)
  double p_star_islanded_w = 0, q_star_islanded_var = 0;  // for the hand-over
  double s_rated_va = 0;                // for the participation factors
  std::vector<RelayedSetpointData> relayed = {};  // every other MG's the sender knows
};

// agent i -> relays and adjacent agents, every tick.
struct SyncData {
  std::uint16_t ibr_id = 0;
  bool sync_local = false;  // Fig. 2: local check passed
  bool sync = false;        // Fig. 3: local and neighbours' checks passed
  double theta_rad = 0, omega_rad_s = 0;  // PCC angle and frequency when sent
};

}  // namespace nmg
