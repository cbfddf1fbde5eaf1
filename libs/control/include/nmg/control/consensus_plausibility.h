#pragma once
// The agents' plausibility guard (agents.paper.plausibility_guard, off by
// default; docs/attacks.md): a neighbour's consensus sample whose values no
// working IBR can send is refused, as the plant refuses such commands. It
// catches gross falsification (a scaled or offset value far past the
// inverter's limits), not a subtle one inside them.
#include <optional>
#include <string>

#include "nmg/core/messages.h"

namespace nmg::control {

// The limits of one sender, from the scenario (see paper_params.cpp for where each comes from).
struct ConsensusBounds {
  double omega_star_rad_s = 0.0;
  double max_frequency_deviation = 0.0;  // |omega / omega* - 1|, as a fraction
  double max_abs_omega_secondary_rad_s = 0.0;
  double max_abs_q_ratio = 0.0;
  double s_rated_va = 0.0;  // the sender's rating: the only value it may send; |P*|, |Q*| at most this
};

// Why the sample cannot come from a working IBR, or nothing if it may be used.
std::optional<std::string> implausible(const ConsensusData& c, const ConsensusBounds& b);

}  // namespace nmg::control
