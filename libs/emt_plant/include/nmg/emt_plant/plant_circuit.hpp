#pragma once
// Assembly of the plant's circuit: feeder file -> taps -> NMG layout -> EMT circuit, then one
// grid-forming inverter attached at each IBR's slot (the 480 V side of the slot transformer).

#include <memory>
#include <vector>

#include "nmg/emt/breaker.hpp"
#include "nmg/emt_plant/emt_plant_config.hpp"
#include "nmg/feeder/assembled_circuit.hpp"
#include "nmg/feeder/nmg_network.hpp"

namespace nmg::emt_plant {

struct PlantCircuit {
  feeder::NmgNetwork nmg;            // the network model and the layout as applied
  feeder::AssembledCircuit circuit;  // circuit not yet moved into a Simulation
  // Per IBR, in the order of EmtPlantConfig::ibrs.
  std::vector<feeder::InverterSlot> slots;
  std::vector<std::unique_ptr<inverter::GridFormingInverter>> inverters;
  // Per breaker id - 1 (EmtPlantConfig::breaker_ids); point into the circuit's components.
  std::vector<emt::Switch*> breakers;
  ShortCircuits shorts;  // EmtPlantConfig::shorts, open
};

// Reads the feeder (network::DssError), sets the taps, builds the NMG (feeder::LayoutError)
// and attaches the inverters and the shorts. Throws std::invalid_argument for a bad config
// (ShortCircuitError for a short that does not fit the feeder).
PlantCircuit build_plant_circuit(const EmtPlantConfig& config);

}  // namespace nmg::emt_plant
