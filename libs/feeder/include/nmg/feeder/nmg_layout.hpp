// The network of microgrids (NMG) laid over the IEEE 123 feeder, as plain data: which buses
// form each microgrid, the breakers between microgrids, the ties and the grid switch, and
// where each microgrid's inverter connects. The scenario YAML will fill the same structure;
// default_nmg_layout() is the project's default partition (BRIEF section 3, an assumption:
// the paper's partition is not available). Checked by check_nmg_layout (layout_check.hpp).
#pragma once

#include <string>
#include <vector>

namespace nmg::feeder {

struct Microgrid {
  std::string name;                // "mg1"
  std::vector<std::string> buses;  // lower case
  std::string pcc_bus;             // three-phase 4.16 kV bus where the inverter transformer connects
};

// A breaker between two microgrids: an existing switch line, or a new one put in series with
// a line of the feeder (network_edits.hpp: insert_series_breaker, at bus_a's end).
struct InterMgBreaker {
  std::string name;            // "13-18", the relay's name
  std::string mg_a, mg_b;
  std::string bus_a, bus_b;
  std::string switch_line;     // "sw2", or the name of the new switch line
  std::string series_on_line;  // empty for an existing switch; else the line it goes in series with
  bool closed = false;         // state at the start of a run
};

// A normally-open tie between two buses (may close a loop when a scenario closes it).
struct TieSwitch {
  std::string switch_line;
  std::string bus_a, bus_b;
  bool closed = false;
};

struct NmgLayout {
  std::vector<Microgrid> microgrids;
  std::vector<InterMgBreaker> breakers;
  std::vector<TieSwitch> ties;
  std::string grid_switch;                    // the switch to the substation ("sw1")
  bool grid_switch_closed = false;            // false: the NMG is islanded
  std::vector<std::string> substation_buses;  // upstream of the grid switch, in no microgrid

  // Throw std::out_of_range naming what is missing.
  const Microgrid& microgrid(const std::string& name) const;
  const InterMgBreaker& breaker(const std::string& name) const;
  // The microgrid a bus belongs to, or nullptr.
  const Microgrid* microgrid_of_bus(const std::string& bus) const;
};

// BRIEF section 3: 7 microgrids, breakers 13-18 (new on L13), 13-152 (Sw2), 18-135 (Sw3),
// 60-160 (Sw4), 72-76 (new on L73), 97-197 (Sw5), all open; ties Sw7 151-300 and Sw8 54-94
// open; Sw1 open. PCC buses: docs/feeder.md explains each choice.
NmgLayout default_nmg_layout();

}  // namespace nmg::feeder
