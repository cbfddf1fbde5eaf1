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

// Final tap positions printed in the IEEE 123 node test feeder document (results of 2004), in
// steps from neutral: the feeder's grid-connected base case. The one copy of them.
inline constexpr std::string_view kIeee123PublishedTaps =
    "creg1a=7 creg2a=-1 creg3a=0 creg3c=-1 creg4a=8 creg4b=1 creg4c=5";
// parse_tap_steps(kIeee123PublishedTaps).
TapSteps ieee123_published_taps();

}  // namespace nmg::network
