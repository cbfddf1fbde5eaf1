// The network of microgrids (NMG) laid over a feeder, as plain data: which buses form each
// microgrid, where its inverter connects (bus, rating, step-up transformer), the breakers
// between microgrids, the ties and the grid switch, and the agents' communication graph.
// A layout file fills it (nmg/scenario/layout_loader.h, docs/feeder.md "The NMG layout"; the
// project's partition is configs/ieee123/nmg7_layout.yaml); check_nmg_layout
// (layout_check.hpp) checks it against the feeder.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace nmg::feeder {

// The step-up transformer of a microgrid's inverter slot: delta on the inverter's side
// (winding 1), grounded wye on the feeder's (inverter_slot.hpp). Defaults: the IEEE 123
// partition's values (docs/feeder.md).
struct SlotTransformer {
  double lv_kv = 0.48;      // the inverter's line-to-line voltage (BRIEF: 480 V)
  double hv_kv = 4.16;      // the feeder's at the PCC bus
  double x_percent = 5.0;   // leakage reactance on the rating: a typical 1 MVA pad-mount unit
  double r_percent = 0.5;   // total winding resistance, half on each winding
};

struct Microgrid {
  std::string name;                // "mg1"
  std::vector<std::string> buses;  // lower case
  std::string pcc_bus;             // three-phase bus where the inverter's transformer connects
  double rating_kva = 1000.0;      // the inverter's (and its transformer's) rating
  SlotTransformer transformer;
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
  std::vector<Microgrid> microgrids;          // microgrid k (and its IBR) has id k + 1
  std::vector<InterMgBreaker> breakers;       // breaker k has id k + 1 on the breaker topic
  std::vector<TieSwitch> ties;
  std::string grid_switch;                    // the switch to the substation ("sw1")
  // A feeder with no switch there (IEEE 34): the grid switch is a new one, in series with this
  // line at its substation end grid_switch_at_bus (like a breaker's series_on_line). Empty:
  // grid_switch is a switch line of the feeder.
  std::string grid_switch_series_on_line;
  std::string grid_switch_at_bus;
  bool grid_switch_closed = false;            // false: the NMG is islanded
  std::vector<std::string> substation_buses;  // upstream of the grid switch, in no microgrid
  // The agents' communication graph as pairs of microgrid names; unset: the MG adjacency
  // (microgrids that share a breaker are neighbours).
  std::optional<std::vector<std::pair<std::string, std::string>>> communication_edges;

  // Where it was read from, for problems: the file, and each field's "path (line N)".
  std::string source_file;
  std::map<std::string, std::string> field_lines;

  // Throw std::out_of_range naming what is missing.
  const Microgrid& microgrid(const std::string& name) const;
  const InterMgBreaker& breaker(const std::string& name) const;
  // The microgrid a bus belongs to, or nullptr.
  const Microgrid* microgrid_of_bus(const std::string& bus) const;
  // Index of the microgrid (its id - 1); std::out_of_range naming it if there is none.
  std::size_t microgrid_index(const std::string& name) const;
  // The communication graph as microgrid index pairs (a < b for the MG adjacency, in order of
  // a then b; an explicit graph in its own order). Unknown names throw std::out_of_range.
  std::vector<std::pair<std::size_t, std::size_t>> communication_graph() const;
  // "path (line N)" of a field as read, or the path itself.
  std::string where(const std::string& field) const;
};

}  // namespace nmg::feeder
