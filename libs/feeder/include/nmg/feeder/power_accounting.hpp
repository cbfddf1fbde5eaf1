// Instantaneous power of every part of an assembled circuit, from the node voltages and the
// components' own currents: what the sources deliver and where it goes. Averaged over whole
// cycles it is the feeder's power balance (sources = loads + losses).
#pragma once

#include "nmg/emt/simulation.hpp"
#include "nmg/feeder/assembled_circuit.hpp"

namespace nmg::feeder {

struct PowerBreakdown {
  double sources_w = 0.0;       // delivered by the ideal sources (behind their impedance)
  double loads_w = 0.0;         // absorbed by the loads
  double capacitors_w = 0.0;    // absorbed by capacitor banks (0 on average)
  double lines_w = 0.0;         // line sections and source impedances: R losses plus stored energy change
  double switches_w = 0.0;      // breaker poles
  double transformers_w = 0.0;  // winding losses plus stored energy change
  double resistors_w = 0.0;     // anti-floating conductances
  double absorbed_w() const { return loads_w + capacitors_w + lines_w + switches_w + transformers_w + resistors_w; }
  PowerBreakdown& operator+=(const PowerBreakdown& o);
  PowerBreakdown operator*(double factor) const;
};

// After the last step of `sim`, which runs `circuit`'s components.
PowerBreakdown instantaneous_power(const AssembledCircuit& circuit, const emt::Simulation& sim);

// Average over the next `steps` steps of `sim` (it advances the simulation).
PowerBreakdown average_power(const AssembledCircuit& circuit, emt::Simulation& sim, int steps);

}  // namespace nmg::feeder
