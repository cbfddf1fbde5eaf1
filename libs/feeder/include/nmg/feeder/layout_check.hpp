// Checks an NMG layout against the feeder it is laid over, before any edit, and reports every
// problem at once (one per line), each naming the bus, line, breaker or microgrid:
//  * every bus of the feeder is in exactly one microgrid, or upstream of the grid switch, or
//    the dummy end of a tie (network_edits.hpp: land_tie_on_bus); every listed bus exists;
//  * each breaker joins bus_a of mg_a and bus_b of mg_b through its switch line, or, for a new
//    breaker, its host line joins them and the new name is free;
//  * ties and the grid switch are switch lines joining the buses they claim;
//  * with every breaker, tie and the grid switch open, each microgrid is one connected island
//    (lines and transformers) and no element joins two microgrids;
//  * the breakers connect all microgrids (else some could never be synchronized);
//  * each PCC bus is in its microgrid and has the three phases 1, 2, 3.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "nmg/feeder/nmg_layout.hpp"
#include "nmg/network/network.hpp"

namespace nmg::feeder {

class LayoutError : public std::invalid_argument {
 public:
  explicit LayoutError(std::vector<std::string> problems);
  const std::vector<std::string>& problems() const { return problems_; }

 private:
  std::vector<std::string> problems_;
};

// The layout with every bus and line name in lower case (OpenDSS names are case-insensitive;
// the network model keeps them in lower case). Microgrid and breaker names are kept.
NmgLayout lower_cased(NmgLayout layout);

// The problems found (empty: the layout is valid).
std::vector<std::string> layout_problems(const network::Network& feeder, const NmgLayout& layout);
// What is wrong with mg's PCC bus (empty: nothing): not a bus of the feeder, not one of mg's
// buses, or without one of the phases 1, 2, 3. Names in lower case (lower_cased). The layout
// problems include these, prefixed "microgrid NAME: ".
std::vector<std::string> pcc_bus_problems(const network::Network& feeder, const Microgrid& mg);
// Throws LayoutError with every problem.
void check_nmg_layout(const network::Network& feeder, const NmgLayout& layout);

}  // namespace nmg::feeder
