// Checks an NMG layout against the feeder it is laid over, before any edit, and reports every
// problem at once, each at the layout file's field it is about (breakers[0].bus_a) and naming
// the bus, line, breaker or microgrid:
//  * every bus of the feeder is in exactly one microgrid, or upstream of the grid switch, or
//    the dummy end of a tie (network_edits.hpp: land_tie_on_bus); every listed bus exists;
//  * each breaker joins bus_a of mg_a and bus_b of mg_b through its switch line, or, for a new
//    breaker, its host line joins them and the new name is free;
//  * ties and the grid switch are switch lines joining the buses they claim;
//  * with every breaker, tie and the grid switch open, each microgrid is one connected island
//    (lines and transformers) and no element joins two microgrids;
//  * the breakers connect all microgrids (else some could never be synchronized);
//  * each PCC (inverter) bus is in its microgrid and has the three phases 1, 2, 3, and its
//    slot transformer's hv_kv is the bus's base voltage.
// (What the layout alone decides, such as a connected communication graph, the layout's reader
// checks: nmg/scenario/layout_loader.h.)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/network/network.hpp"

namespace nmg::feeder {

struct LayoutProblem {
  std::string field;  // the layout file's field path, "breakers[0].bus_a"
  std::string text;   // "breaker 13-18: bus 13 is in microgrid mg2, not in mg1"
  // "field (line N): text", the line as the layout's reader found it (NmgLayout::where).
  std::string where(const NmgLayout& layout) const;
};

class LayoutError : public std::invalid_argument {
 public:
  LayoutError(const NmgLayout& layout, std::vector<LayoutProblem> problems);
  const std::vector<LayoutProblem>& problems() const { return problems_; }

 private:
  std::vector<LayoutProblem> problems_;
};

// The layout with every bus and line name in lower case (OpenDSS names are case-insensitive;
// the network model keeps them in lower case). Microgrid and breaker names are kept.
NmgLayout lower_cased(NmgLayout layout);

// The problems found (empty: the layout is valid).
std::vector<LayoutProblem> layout_problems(const network::Network& feeder, const NmgLayout& layout);
// What is wrong with mg's PCC bus (empty: nothing): not a bus of the feeder, not one of mg's
// buses, or without one of the phases 1, 2, 3. Names in lower case (lower_cased). The layout
// problems include these, prefixed "microgrid NAME: ".
std::vector<std::string> pcc_bus_problems(const network::Network& feeder, const Microgrid& mg);
// Throws LayoutError with every problem.
void check_nmg_layout(const network::Network& feeder, const NmgLayout& layout);

}  // namespace nmg::feeder
