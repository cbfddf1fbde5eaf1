#pragma once
// The in-process reference mode: a PhasorNetwork in closed loop with one
// IbrController per inverter and one relay per breaker, stepped in lockstep
// at the control period, without DDS or the EMT plant. Deterministic: the
// same spec gives the same run, bit for bit.
//
// Per tick k (t = k h), in this order:
//  1. the breaker commands of tick k-1 are applied (Kron reduction redone);
//  2. the sources take the commands of tick k-1: V = v_ref, delta = delta_ref
//     + h (omega_ref - omega*) (the plant ramps delta between ticks);
//  3. the network is solved; P, Q pass a first-order low-pass (exact ZOH);
//     the measured frequency is omega* + (theta_k - theta_k-1) / h;
//  4. every live agent steps on what was published up to tick k-1: consensus
//     samples (sent when the T_com schedule fires, first tick at or after each
//     multiple of T_com) with their ages, and the sync flags of tick k-1;
//  5. every relay steps on the sync flags of tick k-1.
// A sample is thus due no earlier than the tick after it was sent, as in the
// distributed run with zero latency.
#include <cstdint>
#include <utility>
#include <vector>

#include "nmg/control/ibr_controller.h"
#include "nmg/control/reference/phasor_network.h"
#include "nmg/control/relay_logic.h"

namespace nmg::control::reference {

struct ReferenceNmgSpec {
  PhasorNetworkSpec network;          // network.inverters[k] is the IBR of MG k + 1
  std::vector<BreakerLink> breakers;  // breakers[b] joins two MGs; Branch::breaker == b
  std::uint64_t breakers_initially_closed = 0;
  std::vector<std::pair<MgId, MgId>> communication_links;  // undirected
  std::vector<IbrControllerParams> ibrs;                   // ibrs[k].id == k + 1
  std::vector<double> initial_delta_rad;                   // empty: all 0
  Nanoseconds consensus_period_ns = paper::kCommunicationPeriodNs;  // T_com
  // P, Q measurement low-pass corner (Pogaku et al., brief); 0 = unfiltered.
  double measurement_filter_rad_s = 31.4;
  bool relays_enabled = true;  // false: breakers only move by command_breakers()
  // Every agent's setpoint ledger starts with every MG's islanded setpoints
  // (the paper's tertiary-level option); false: agents learn them from their
  // direct neighbours' consensus samples only (see participation.h).
  bool preload_setpoint_ledgers = true;
  RelayLogicParams relay;
};

struct IbrSnapshot {
  MeasurementData measured;
  IbrControllerOutputs outputs;  // of this tick
  IbrControllerState state;      // after this tick
  bool lost = false;
};

struct NmgSnapshot {
  std::int64_t tick = -1;
  Nanoseconds time_ns = 0;
  std::uint64_t breakers_closed = 0;  // as applied at this tick
  std::vector<IbrSnapshot> ibrs;
};

class ReferenceNmg {
 public:
  explicit ReferenceNmg(ReferenceNmgSpec spec);

  void step();
  void run_until(Nanoseconds t_ns);  // steps while the next tick is at or before t_ns

  const NmgSnapshot& snapshot() const { return snapshot_; }
  const PhasorNetwork& network() const { return network_; }
  const IbrController& controller(MgId id) const { return agents_.at(id - 1u).controller; }
  IbrController& controller(MgId id) { return agents_.at(id - 1u).controller; }
  Nanoseconds control_period_ns() const { return period_ns_; }

  // Disturbances and faults, applied from the next tick.
  void set_load_scale(std::size_t load_index, double factor) { network_.set_load_scale(load_index, factor); }
  void command_breakers(std::uint64_t closed_mask) { pending_breakers_ = closed_mask; }
  // The agent stops; its inverter holds its last command; the others see it lost.
  void lose_agent(MgId id) { agents_.at(id - 1u).lost = true; }

 private:
  struct Published {
    bool received = false;
    std::int64_t tick = 0;
    ConsensusData consensus;
  };
  struct SyncPublished {
    bool received = false;
    SyncData sync;  // the sender's flags, PCC angle and frequency
  };
  struct Agent {
    IbrController controller;
    std::vector<MgId> communication_neighbours;
    std::vector<MgId> adjacent_mgs;
    std::vector<NeighbourConsensus> consensus_inputs;
    std::vector<AdjacentSync> adjacent_inputs;
    IbrControllerOutputs last_outputs;
    bool has_command = false;
    bool lost = false;
  };

  void apply_plant(std::int64_t tick);
  void step_agents(std::int64_t tick);
  void step_relays();
  SampleAge consensus_age(MgId sender, std::int64_t tick) const;

  ReferenceNmgSpec spec_;
  Nanoseconds period_ns_;
  PhasorNetwork network_;
  ClusterMap clusters_;
  std::vector<Agent> agents_;
  std::vector<BreakerLatchState> latches_;
  std::vector<Published> consensus_board_;       // visible from the tick after sending
  std::vector<Published> consensus_outbox_;
  std::vector<SyncPublished> sync_board_;        // flags of the previous tick
  std::vector<SyncPublished> sync_outbox_;
  std::uint64_t applied_breakers_ = 0;
  std::uint64_t pending_breakers_ = 0;
  Eigen::VectorXd source_v_, source_delta_;
  Eigen::VectorXd p_filtered_, q_filtered_, theta_previous_;
  InverterFlows flows_;
  NmgSnapshot snapshot_;
};

}  // namespace nmg::control::reference
