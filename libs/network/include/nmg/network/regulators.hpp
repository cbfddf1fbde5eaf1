// Fixed regulator taps: the caller (scenario, CLI, test) says where each regulator sits.
#pragma once

#include "nmg/network/network.hpp"

#include <map>
#include <string>
#include <string_view>

namespace nmg::network {

// Tap positions in steps from neutral, keyed by RegControl or transformer name (any case).
using TapSteps = std::map<std::string, int>;

// Sets each named regulator's controlled winding to tap = 1 + step * tap_step_pu().
// Throws std::invalid_argument for an unknown name or a step outside [min_tap, max_tap].
void set_regulator_taps(Network& network, const TapSteps& steps);

// Parses "creg1a=7,creg2a=-1" (commas or spaces between entries).
// Throws std::invalid_argument on a malformed entry.
TapSteps parse_tap_steps(std::string_view text);

}  // namespace nmg::network
