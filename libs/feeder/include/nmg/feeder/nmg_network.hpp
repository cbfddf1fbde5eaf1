// The islanded network of microgrids as a network model: the feeder with the layout applied
// (new series breakers, ties landed on their buses, every switch at its layout state) and one
// inverter slot per microgrid. build_emt_circuit and the phasor solver both take the result.
#pragma once

#include "nmg/feeder/inverter_slot.hpp"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/network/network.hpp"

namespace nmg::feeder {

struct NmgNetwork {
  network::Network network;
  // The layout as applied: names in lower case, and each microgrid's bus list completed with
  // the buses the edits added (a new breaker's bus joins mg_b, a slot's 480 V bus its microgrid).
  NmgLayout layout;
};

// Checks the layout against the feeder first (check_nmg_layout: LayoutError with every
// problem). The feeder's regulators keep the taps it has.
NmgNetwork build_nmg_network(network::Network feeder, const NmgLayout& layout, const SlotOptions& slots = {});

}  // namespace nmg::feeder
