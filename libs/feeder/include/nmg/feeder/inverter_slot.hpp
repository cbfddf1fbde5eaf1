// Where each microgrid's grid-forming inverter connects: a delta/grounded-wye transformer
// (the layout's, per microgrid: 0.48/4.16 kV on IEEE 123) from a new 480 V bus to the
// microgrid's PCC bus, and (for now) a stub ideal
// three-phase voltage source on the 480 V side that the inverter model replaces.
//
// The 4.16 kV winding is grounded wye so that the feeder's single-phase line-to-neutral loads
// have a zero-sequence return path in an islanded microgrid (BRIEF section 3); the 480 V delta
// blocks the inverter from that zero sequence. Both live in the network model, so the phasor
// solver sees the same circuit as the EMT.
#pragma once

#include <string>
#include <vector>

#include "nmg/emt/controlled_source.hpp"
#include "nmg/feeder/assembled_circuit.hpp"
#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/network/network.hpp"

namespace nmg::feeder {

// Every value is a documented, configurable choice (docs/feeder.md). The transformer's rating,
// voltages and impedance are each microgrid's own (Microgrid::rating_kva, ::transformer).
struct SlotOptions {
  double ppm_antifloat = 1.0;   // OpenDSS default: keeps the 480 V delta referenced to ground
                                // when no source is connected to it
  bool stub_sources = true;     // false: the 480 V side is left for the inverter model
  double stub_pu = 1.0;         // stub EMF, on the transformer's lv_kv
  double stub_angle_deg = 0.0;  // of phase a on the 480 V side (the 4.16 kV side leads by 30 deg)
  double stub_x_ohm = 1e-4;     // a nearly ideal source, like the feeder's own Vsource
  double stub_r_ohm = 0.0;      // its series resistance (served_load: the inverter's grid-side L_g, R_g)
};

// Names of a slot's elements in the network: bus, transformer and source all "ibr_<mg>".
std::string slot_name(const std::string& microgrid);

// Adds the slot of microgrid `mg` at its PCC bus (three-phase) to the network, with its
// rating and transformer. Throws std::invalid_argument naming the microgrid if the bus is
// missing or not three-phase.
void add_inverter_slot(network::Network& network, const Microgrid& mg, const SlotOptions& options);

// A slot in an assembled circuit: what the inverter model connects to.
struct InverterSlot {
  std::string microgrid;
  std::string pcc_bus;
  emt::Nodes<3> lv_nodes{};   // 480 V side (phases a, b, c): the inverter's filter connects here
  emt::Nodes<3> pcc_nodes{};  // 4.16 kV side
  emt::SinusoidalVoltageSource<3>* stub = nullptr;  // nullptr without stub sources
};

// One slot per microgrid of the layout, in its order. Throws std::out_of_range if a slot is
// not in the circuit.
std::vector<InverterSlot> inverter_slots(const AssembledCircuit& circuit, const NmgLayout& layout);

}  // namespace nmg::feeder
