#pragma once
// The neighbour sums of eqs. (6)-(8): sum_j w_ij (x_i - x_j) over the
// neighbours whose data is fresh. Stale, missing and lost neighbours drop out
// of the sum (their weight is not counted either), so a silent neighbour
// cannot pull the others towards its last value.
#include <span>

#include "nmg/control/neighbour_data.h"

namespace nmg::control {

struct ConsensusSum {
  double disagreement = 0.0;   // sum_j w_ij (x_i - x_j), fresh terms only
  double neighbour_sum = 0.0;  // sum_j w_ij x_j, fresh terms only
  double total_weight = 0.0;   // sum_j w_ij, fresh terms only
};

ConsensusSum consensus_sum(double own_value, std::span<const NeighbourTerm> neighbours);

// Same over angles, each difference wrapped to (-pi, pi].
double phase_disagreement_rad(double own_theta_rad, std::span<const NeighbourTerm> neighbours);

}  // namespace nmg::control
