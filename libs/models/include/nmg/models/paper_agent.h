#pragma once
// The paper's IBR agent behind the agent core: turns what the link model
// delivered into the control library's inputs (IBR ids to MG ids, sample
// ages, the breaker mask to electrical clusters; the samples themselves pass
// as they are, one type: nmg/core/messages.h) and the controller's outputs
// into the command, consensus and sync samples. No control law here.
#include <cstdint>
#include <optional>
#include <vector>

#include "nmg/control/consensus_plausibility.h"
#include "nmg/control/ibr_controller.h"
#include "nmg/scenario/scenario.h"
#include "nmg/sim/agent_model.h"

namespace nmg::models {

class PaperAgent final : public sim::CopyableModel<PaperAgent, sim::AgentModel> {
 public:
  // Throws InputError for a bad agents.paper section or a missing setpoint.
  PaperAgent(const Scenario& s, std::uint16_t ibr_id);

  sim::AgentTickOutput step(const sim::AgentTickInput& in) override;
  void rejoin(const sim::AgentTickInput& in) override;

  // omega_secondary_rad_s, e_v, delta_ref_rad, omega_ref_rad_s, v_ref_v, p_star_w, q_star_var,
  // sync_local, sync, soft_start_active, freq_error_hz, voltage_error_fraction, phase_sum_rad,
  // tie_trim_fraction, tie_unbalance_re, tie_unbalance_im.
  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;

  const control::IbrControllerOutputs& last_outputs() const { return last_; }

  // A breaker of this IBR's MG: where its sides sit in ClockData::breaker_side_v_pu.
  struct MyTie {
    std::uint16_t breaker_id = 0;
    std::size_t own_slot = 0, far_slot = 0;
  };

 private:
  void convert_inputs(const sim::AgentTickInput& in);
  const std::optional<HeldSample<ConsensusData>>& screened(std::size_t j,
                                                           const sim::NeighbourView<ConsensusData>& view);
  std::vector<RelayedSetpointData> relayed_setpoints() const;
  control::IbrControllerInputs controller_inputs(const sim::AgentTickInput& in) const;
  std::uint64_t cluster_mask(IdMask breakers_closed) const;
  void follow_plant_openings(IdMask breakers_reset);
  void read_open_ties(const sim::ClockData& clock);


  ControlClock clock_;
  std::vector<control::MgId> mg_of_ibr_;  // indexed by IBR id
  std::vector<std::uint16_t> breaker_ids_;  // breaker id of each ClusterMap link, in order
  std::vector<MyTie> my_ties_;  // the breakers of this IBR's MG
  IdMask my_breakers_ = 0;      // the same as a mask; declared after my_ties_, made from it
  IdMask seen_reset_ = 0;   // the clock's breakers_reset at the previous tick
  control::ClusterMap clusters_;
  control::IbrController controller_;
  // Per-tick inputs, sized once.
  std::vector<control::NeighbourConsensus> consensus_;
  std::vector<control::AdjacentSync> adjacent_;
  std::vector<control::TieSides> open_ties_;
  control::IbrControllerOutputs last_;
  bool was_ramping_ = true;  // for the soft_start_done event
  // The plausibility guard (agents.paper.plausibility_guard, docs/attacks.md):
  // the bounds of each sender by IBR id (empty: off), and per neighbour its
  // newest sample that passed and the send tick of the newest one looked at.
  std::vector<control::ConsensusBounds> bounds_of_ibr_;
  struct Screened {
    std::optional<HeldSample<ConsensusData>> accepted;
    Tick looked_at = -1;
  };
  std::vector<Screened> screened_;
  std::vector<sim::LogicEvent> refusals_;  // of this tick's convert_inputs
};

}  // namespace nmg::models
