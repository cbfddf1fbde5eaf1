#include "nmg/control/participation.h"

namespace nmg::control {

ClusterShare cluster_share(MgId self, const IslandedSetpoint& own, const ClusterMap& clusters,
                           const SetpointLedger& ledger) {
  IslandedSetpoint total = own;
  ClusterShare share;
  for (std::size_t index = 0; index < clusters.mg_count(); ++index) {
    const auto mg = static_cast<MgId>(index + 1u);
    if (mg == self || !clusters.connected(self, mg)) continue;
    ++share.cluster_size;
    const std::optional<IslandedSetpoint>& entry = ledger.find(mg);
    if (!entry) {
      share.complete = false;
      continue;
    }
    total.p_star_w += entry->p_star_w;
    total.q_star_var += entry->q_star_var;
    total.s_rated_va += entry->s_rated_va;
  }
  if (!share.complete) {
    share.alpha = 0.0;  // unknown: the total rating is not known
    share.p_star_w = own.p_star_w;
    share.q_star_var = own.q_star_var;
    return share;
  }
  share.alpha = own.s_rated_va / total.s_rated_va;
  share.p_star_w = share.alpha * total.p_star_w;
  share.q_star_var = share.alpha * total.q_star_var;
  return share;
}

}  // namespace nmg::control
