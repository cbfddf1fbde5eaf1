#include "nmg/control/consensus_sum.h"

#include "nmg/control/angle.h"

namespace nmg::control {

ConsensusSum consensus_sum(double own_value, std::span<const NeighbourTerm> neighbours) {
  ConsensusSum sum;
  for (const NeighbourTerm& term : neighbours) {
    if (term.freshness != Freshness::fresh || term.weight == 0.0) continue;
    sum.disagreement += term.weight * (own_value - term.value);
    sum.neighbour_sum += term.weight * term.value;
    sum.total_weight += term.weight;
  }
  return sum;
}

double phase_disagreement_rad(double own_theta_rad, std::span<const NeighbourTerm> neighbours) {
  double sum = 0.0;
  for (const NeighbourTerm& term : neighbours) {
    if (term.freshness != Freshness::fresh || term.weight == 0.0) continue;
    sum += term.weight * phase_difference(own_theta_rad, term.value);
  }
  return sum;
}

}  // namespace nmg::control
