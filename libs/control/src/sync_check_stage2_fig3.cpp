#include "nmg/control/sync_check_stage2_fig3.h"

namespace nmg::control {

bool sync_check_stage2(const SyncStage2Inputs& in) {
  if (!in.sync_local) return false;
  for (const PeerFlag& peer : in.adjacent_sync_local) {
    if (peer.freshness == Freshness::lost) continue;
    if (peer.freshness != Freshness::fresh || !peer.value) return false;
  }
  return true;
}

}  // namespace nmg::control
