#pragma once
// Participation factors and the setpoint hand-over at connection (paper
// Section IV): in a connected cluster C,
//   alpha_i = S_rated,i / sum_{j in C} S_rated,j
//   P_i* = alpha_i sum_{j in C} P_j,islanded*,  Q_i* = alpha_i sum_{j in C} Q_j,islanded*
// Each agent computes it locally from a ledger of the per-MG islanded
// setpoints and ratings. The ledger is filled from (1) the agent's own values,
// (2) every consensus sample received (Consensus carries the sender's
// islanded setpoints and rating) and, for MGs more than one communication hop
// away, (3) either entries preloaded from the scenario (the paper's
// "determined by the operator at the tertiary level beforehand") or entries
// relayed by neighbours (flooding: the Consensus sample's `relayed` list).
// The values are static per MG, so a ledger entry never ages. The hand-over
// is applied only when the ledger covers the whole cluster; until then the IBR
// keeps its islanded setpoints (and reports it), since a share computed over
// part of a cluster would not sum to the cluster total.
#include <cstddef>
#include <optional>
#include <vector>

#include "nmg/control/topology_gains.h"

namespace nmg::control {

struct IslandedSetpoint {
  double p_star_w = 0.0;     // islanded P*: the MG's own served load (Section IV)
  double q_star_var = 0.0;   // islanded Q*
  double s_rated_va = 0.0;   // rating of the MG's IBR
};

class SetpointLedger {
 public:
  explicit SetpointLedger(std::size_t mg_count) : entries_(mg_count) {}

  void record(MgId mg, const IslandedSetpoint& setpoint) { entries_.at(mg - 1u) = setpoint; }
  const std::optional<IslandedSetpoint>& find(MgId mg) const { return entries_.at(mg - 1u); }
  std::size_t mg_count() const { return entries_.size(); }

 private:
  std::vector<std::optional<IslandedSetpoint>> entries_;
};

struct ClusterShare {
  double alpha = 1.0;        // participation factor
  double p_star_w = 0.0;     // P_i* to use in eq. (4)
  double q_star_var = 0.0;   // Q_i* to use in eq. (5)
  std::size_t cluster_size = 1;
  bool complete = true;      // false: ledger lacks a cluster member, islanded setpoints kept
};

// own: this MG's islanded setpoints (used whatever the ledger holds for it).
ClusterShare cluster_share(MgId self, const IslandedSetpoint& own, const ClusterMap& clusters,
                           const SetpointLedger& ledger);

}  // namespace nmg::control
