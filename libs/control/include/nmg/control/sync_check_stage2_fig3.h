#pragma once
// Second-stage synchronization check, paper Fig. 3: IBR_SYNC,i is the AND of
// the IBR's own local check and the local checks of the IBRs of the
// physically adjacent MGs (the adjacency is the caller's: the MGs on the
// other side of each breaker of this MG). A stale or missing adjacent flag
// makes it false; a lost adjacent IBR is dropped (its own breaker cannot
// close, as its relay never sees a fresh flag from it, and the other
// breakers of this MG need not wait for it forever).
#include <span>

#include "nmg/control/neighbour_data.h"

namespace nmg::control {

struct SyncStage2Inputs {
  bool sync_local = false;                      // own IBR_SYNC,LOCAL,i
  std::span<const PeerFlag> adjacent_sync_local;  // IBR_SYNC,LOCAL,j of adjacent MGs
};

bool sync_check_stage2(const SyncStage2Inputs& in);

}  // namespace nmg::control
