#include "nmg/control/phase_consensus_eq8.h"

#include "nmg/control/angle.h"
#include "nmg/control/consensus_sum.h"

namespace nmg::control {

double phase_rate_rad_s(const PhaseConsensusParams& params, const PhaseConsensusInputs& in) {
  return in.omega_error_rad_s -
         params.d_gain_per_s * phase_disagreement_rad(in.theta_rad, in.theta_neighbours);
}

PhaseConsensusState phase_consensus_step(const PhaseConsensusParams& params,
                                         const PhaseConsensusState& state,
                                         const PhaseConsensusInputs& in, double h_s) {
  return PhaseConsensusState{wrap_to_pi(state.delta_rad + h_s * phase_rate_rad_s(params, in))};
}

}  // namespace nmg::control
