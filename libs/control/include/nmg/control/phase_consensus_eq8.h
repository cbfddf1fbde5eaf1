#pragma once
// Phase consensus, paper eq. (8), replacing eq. (1) while the MGs are apart:
//   d delta_i/dt = (omega_i - omega*) - sum_j d_ij (theta_i - theta_j)
// theta are PCC angles against the nominal-frequency frame; each difference is
// wrapped to (-pi, pi] so that 179 deg and -179 deg are 2 deg apart, not 358.
// Discretization: the rate is held over the control step (exact ZOH of a
// pure integrator); delta is kept wrapped to (-pi, pi].
#include <span>

#include "nmg/control/neighbour_data.h"
#include "nmg/control/paper_parameters.h"

namespace nmg::control {

struct PhaseConsensusParams {
  double d_gain_per_s = paper::kEdgeGainDPerS;  // scales d_ij in {0,1}, 1/s (Table II, SI)
};

struct PhaseConsensusState {
  double delta_rad = 0.0;  // phase reference against the nominal-frequency frame
};

struct PhaseConsensusInputs {
  double omega_error_rad_s = 0.0;  // omega_i - omega*, droop output eq. (4)
  double theta_rad = 0.0;          // own measured PCC angle
  std::span<const NeighbourTerm> theta_neighbours;  // theta_j, weight d_ij
};

// d delta_i/dt, eq. (8).
double phase_rate_rad_s(const PhaseConsensusParams& params, const PhaseConsensusInputs& in);

PhaseConsensusState phase_consensus_step(const PhaseConsensusParams& params,
                                         const PhaseConsensusState& state,
                                         const PhaseConsensusInputs& in, double h_s);

}  // namespace nmg::control
