// Turns the element definitions read from the files into the network model: node lists,
// whole-section matrices in SI units, per-phase load and capacitor pieces, bus voltage bases.
#pragma once

#include "dss_specs.hpp"
#include "nmg/network/network.hpp"

namespace nmg::network::detail {

Network build_network(const FeederSpec& feeder);

}  // namespace nmg::network::detail
