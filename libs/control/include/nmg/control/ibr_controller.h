#pragma once
// One IBR's controller, called by its agent once per control tick: soft
// start, setpoint hand-over, droop (eqs. 4-5), phase consensus (eq. 8), DAPI
// (eqs. 6-7) and the two sync stages (Figs. 2-3), with the consensus gains
// switched by topology. Everything it knows about other processes arrives in
// the inputs with its age; it holds no clock and does no I/O.
//
// Tick order: the references are computed from the state at this tick and
// the inputs, then the state advances one control period. The phase
// reference delta is the state at this tick, omega_ref is omega* + d delta/dt
// over the coming period, so a plant that ramps delta at omega_ref between
// ticks meets the next delta exactly.
#include <complex>
#include <cstddef>
#include <span>
#include <vector>

#include "nmg/control/dapi_eq6_7.h"
#include "nmg/control/droop_eq4_5.h"
#include "nmg/control/participation.h"
#include "nmg/control/phase_consensus_eq8.h"
#include "nmg/control/soft_start.h"
#include "nmg/control/sync_check_local_fig2.h"
#include "nmg/control/tie_voltage_matching.h"
#include "nmg/control/topology_gains.h"
#include "nmg/core/messages.h"

namespace nmg::control {

struct IbrControllerParams {
  MgId id = 1;
  IslandedSetpoint islanded{.p_star_w = 0.0, .q_star_var = 0.0,
                            .s_rated_va = brief::kRatedPowerVa};  // scenario: the MG's load
  // Q_i* of eq. (7)'s b-term, r_i = Q_i / Q_i*: by default the IBR's share of
  // the whole NMG's islanded Q* once every MG is connected (paper; set by the
  // scenario reader, paper_params.cpp), held constant so that the term never
  // divides by a cluster setpoint that is zero or negative mid-cascade. The
  // named variant `rated` puts the IBR's rating here.
  double q_ratio_base_var = brief::kRatedPowerVa;
  DroopParams droop;
  DapiParams dapi;
  PhaseConsensusParams phase;
  SoftStartParams soft_start;
  SyncCheckLocalParams sync_local;
  TieVoltageMatchingParams tie_matching;  // an addition to the paper's scheme
  Nanoseconds control_period_ns = paper::kControlPeriodNs;  // 11.1 ms (Section IV)
  // A consensus sample (every T_com = 1 s) older than this is not used: 2.5
  // T_com tolerates one lost sample plus 0.5 s of latency (chosen).
  Nanoseconds consensus_max_age_ns = 2500 * kNsPerMilli;
  // A neighbour's sync flag (every tick) older than this is not used (chosen,
  // as for the relay: see RelayLogicParams).
  Nanoseconds sync_flag_max_age_ns = 500 * kNsPerMilli;
  bool hand_over_setpoints = true;  // Section IV; false keeps the islanded setpoints
};

// The samples are the messages themselves (nmg/core/messages.h): an agent
// hands over what it received, the controller returns what to send.
//
// A communication neighbour's newest consensus sample, as sent (its ibr_id
// is the sender's IBR id, unused here).
struct NeighbourConsensus {
  MgId ibr_id = 0;  // a communication neighbour
  SampleAge age;
  ConsensusData last;  // meaningful when age.received
};

// A physically adjacent MG's newest sync sample (every tick).
struct AdjacentSync {
  MgId ibr_id = 0;  // the IBR of a physically adjacent MG
  SampleAge age;
  SyncData last;  // its sync_local flag, PCC angle and frequency when sent; meaningful when age.received
};

struct IbrControllerInputs {
  Nanoseconds time_ns = 0;  // since the run's t = 0 (drives the soft start)
  MeasurementData measured;  // ibr_id unused
  std::span<const NeighbourConsensus> consensus;  // every communication neighbour
  std::span<const AdjacentSync> adjacent;         // every physically adjacent MG
  std::span<const TieSides> open_ties;            // every open breaker of this MG
};

struct IbrControllerState {
  DapiState dapi;
  PhaseConsensusState phase;
  DwellState sync_dwell;
  double tie_trim_fraction = 0.0;  // V* trim of the tie voltage matching, of nominal
  std::complex<double> tie_unbalance_ref{};  // its negative-sequence reference, V2/V1 at the PCC
};

struct IbrControllerOutputs {
  // Command.
  double omega_ref_rad_s = 0.0;
  double v_ref_v = 0.0;
  double delta_ref_rad = 0.0;
  std::complex<double> unbalance_ref{};  // V2/V1 at the PCC (tie_voltage_matching.h)
  // Consensus sample to publish when the T_com schedule fires: ibr_id is the
  // MG id and relayed is empty (both the agent's to fill).
  ConsensusData consensus;
  // SyncStatus.
  bool sync_local = false;  // Fig. 2
  bool sync = false;        // Fig. 3
  // Diagnostics.
  DroopOutputs droop;
  SyncCheckLocalResult local_check;
  ClusterShare share;
  bool soft_start_active = false;
};

class IbrController {
 public:
  IbrController(IbrControllerParams params, std::size_t mg_count,
                IbrControllerState initial = IbrControllerState{});

  IbrControllerOutputs step(const IbrControllerInputs& in, const ClusterMap& clusters);
  // A bumpless start mid-run (a restarted agent, or one back from a pause):
  // the secondary states are set so that this tick's droop gives exactly the
  // measured frequency and voltage, the phase reference is the measured PCC
  // angle, and the sync dwell starts over. Zeros would step the references
  // by up to m (P - P*) and n (Q - Q*) and upset the neighbours.
  void resume_from(const IbrControllerInputs& in, const ClusterMap& clusters);

  const IbrControllerParams& params() const { return params_; }
  // The Fig. 2 dwell starts over: a breaker of this MG was opened by the
  // plant (a trip), so the next closing needs the conditions held afresh.
  void restart_sync_check() { state_.sync_dwell = DwellState{}; }

  const IbrControllerState& state() const { return state_; }
  // Preload entries here for MGs beyond one communication hop (participation.h).
  SetpointLedger& ledger() { return ledger_; }
  const SetpointLedger& ledger() const { return ledger_; }

 private:
  void learn_setpoints(std::span<const NeighbourConsensus> consensus);
  // Section IV: the participation share once connected, else the islanded setpoints.
  ClusterShare current_share(const ClusterMap& clusters) const;
  void build_neighbour_terms(const IbrControllerInputs& in, const ClusterMap& clusters,
                             bool soft_start_active);
  void build_adjacent_flags(std::span<const AdjacentSync> adjacent);
  double current_angle(const NeighbourConsensus& n, std::span<const AdjacentSync> adjacent) const;

  IbrControllerParams params_;
  IbrControllerState state_;
  SetpointLedger ledger_;
  // Per-tick scratch, sized once: a tick allocates nothing after the first.
  std::vector<NeighbourTerm> omega_terms_;
  std::vector<NeighbourTerm> q_ratio_terms_;
  std::vector<NeighbourTerm> theta_terms_;      // as sent: eq. (8)
  std::vector<NeighbourTerm> theta_now_terms_;  // brought to this tick: Fig. 2
  std::vector<PeerFlag> adjacent_flags_;
};

}  // namespace nmg::control
