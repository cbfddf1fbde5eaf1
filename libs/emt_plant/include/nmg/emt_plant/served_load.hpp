#pragma once
// The load each islanded microgrid serves at nominal voltage and frequency: what the paper's
// P* and Q* are ("the respective islanded MG served load", Sec. IV), computed the way the
// operator's tertiary level would beforehand, with the phasor power flow of the plant's own
// circuit. Each inverter is an ideal source at V* (1 pu on the 480 V side) behind its grid-side
// filter inductor when it measures at the filter capacitor, every breaker open, the loads as
// the EMT solves them (constant impedance). The served load includes the microgrid's line,
// transformer and capacitor contributions, so a droop with these setpoints needs no secondary
// correction while islanded (docs/control.md, "Setpoints").

#include <cstdint>
#include <string>
#include <vector>

#include "nmg/emt_plant/emt_plant_config.hpp"

namespace nmg::emt_plant {

struct ServedLoad {
  std::uint16_t ibr_id = 0;
  std::string microgrid;
  double p_w = 0.0;    // delivered by the inverter at its measuring point
  double q_var = 0.0;
  double v_pcc_pu = 0.0;  // smallest phase voltage at the PCC bus, pu of its base
};

// Per IBR, in the order of config.ibrs. Throws like build_plant_circuit, and
// std::runtime_error if the power flow fails.
std::vector<ServedLoad> islanded_served_load(const EmtPlantConfig& config);

}  // namespace nmg::emt_plant
