// From the network model (OpenDSS data) to the EMT circuit as data: the modelling choices.
//
//  * every bus node is an EMT node ("bus.phase"); a source adds its internal nodes;
//  * a Line is a coupled N x N pi section (R, L = X / omega, C split half at each end);
//  * a switch line is a Breaker (closed / open resistance of AssemblyOptions::breaker);
//  * every load is constant impedance at its rated voltage, G = P / V^2, B = Q / V^2 per piece
//    (wye piece phase to neutral, delta piece phase to phase), whatever its OpenDSS model:
//    the phasor solver's constant_impedance_loads option models the same thing;
//  * a capacitor is a C (or an L for a negative kvar) per piece;
//  * a transformer or regulator is a coupled-winding Transformer<2> at its taps, plus
//    OpenDSS's anti-floating conductance to ground (ppm) at both ends of every winding;
//  * a Vsource is an ideal sinusoidal source behind its impedance matrix (a coupled R-L).
// See docs/feeder.md.
#pragma once

#include <string>
#include <vector>

#include "nmg/emt/breaker.hpp"
#include "nmg/feeder/circuit_description.hpp"
#include "nmg/network/network.hpp"

namespace nmg::feeder {

struct AssemblyOptions {
  // An open switch stays a resistance (emt/breaker.hpp); closed, it is the feeder's own
  // (switch_closed_r_ohm).
  double switch_open_r_ohm = emt::BreakerParameters{}.open_r_ohm;
  // Switch lines held open whatever the data says (any case), e.g. {"sw1"}. A name that is
  // not a switch line of the network is an error.
  std::vector<std::string> open_switches;
  // The network's Vsources (the grid). false leaves them out (an islanded circuit whose
  // sources the caller adds).
  bool include_sources = true;
};

// A line that is a switch: OpenDSS switch=yes, or a jumper with neither reactance nor
// capacitance (how the IEEE 123 master writes its switches: 1 micro-ohm, X = 0, C = 0), which
// has no inductance for a pi section to integrate.
bool is_switch_line(const network::Line& line);

// A closed switch line's resistance per pole: the feeder's own, the mean of the diagonal of
// its R (IEEE 123: 1e-3 ohm x 0.001 = 1 micro-ohm), so that the exported circuit, the EMT and
// `nmg powerflow` solve the same switch. Throws std::invalid_argument when it is not > 0.
double switch_closed_r_ohm(const network::Line& line);

// Element names in the description carry their OpenDSS class: "line.l13", "load.s1a", ...
std::string element_name(const std::string& opendss_class, const std::string& name);

// Throws std::invalid_argument naming the element and the problem for anything the EMT
// cannot represent (unknown switch name, a line without inductance, a node not on its bus...).
CircuitDescription describe_network(const network::Network& network, const AssemblyOptions& options = {});

// The network that a phasor solver must solve to see the same circuit as the EMT: every
// switch line at its closed resistance (switch_closed_r_ohm on each pole, no X, no C),
// and the switches AssemblyOptions holds open opened.
network::Network phasor_equivalent_network(network::Network network, const AssemblyOptions& options = {});

}  // namespace nmg::feeder
