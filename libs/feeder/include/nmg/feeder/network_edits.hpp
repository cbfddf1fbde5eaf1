// Edits of the network model that the microgrid layout needs and OpenDSS data lacks.
#pragma once

#include <string>

#include "nmg/network/network.hpp"

namespace nmg::feeder {

// Puts a new switch line `breaker` in series with `line` at its end on `at_bus`:
//   at_bus -> breaker -> new bus (named `breaker`) -> line -> the line's other end.
// The line keeps its impedance; the breaker has r = closed_r_ohm per pole, no X, no C (the
// EMT replaces it with a Breaker anyway). The new bus has the nodes and voltage base of the
// line's end. Returns the new bus's name. Throws std::invalid_argument if the line does not
// exist or does not end on at_bus, or if an element or bus of that name exists already.
std::string insert_series_breaker(network::Network& network, const std::string& line, const std::string& breaker,
                                  const std::string& at_bus, double closed_r_ohm, bool closed);

// Opens or closes a switch line (feeder/describe_network.hpp: is_switch_line). Throws
// std::invalid_argument if the line does not exist or is not a switch.
void set_switch_closed(network::Network& network, const std::string& line, bool closed);

// The IEEE 123 master writes each normally-open tie as a switch to a dummy bus "<bus>_open"
// that nothing else touches (Sw7 151 - 300_OPEN, Sw8 54 - 94_OPEN). This lands the tie on
// `bus` instead and removes the dummy bus, so that a scenario can close it. Does nothing if
// the tie already ends on `bus`. Throws std::invalid_argument otherwise.
void land_tie_on_bus(network::Network& network, const std::string& line, const std::string& bus);

}  // namespace nmg::feeder
