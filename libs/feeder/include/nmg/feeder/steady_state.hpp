// Node voltage phasors of an assembled circuit from a phasor power-flow solution, in the EMT
// convention (peak volts, v(t) = Re(V exp(j w t))), for Simulation::initialize_from_phasors and
// for comparing the EMT's fundamental phasors with the phasor solver.
#pragma once

#include <complex>
#include <vector>

#include "nmg/feeder/circuit_description.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::feeder {

// One phasor per node of `circuit`: bus nodes from the power flow (rms -> peak; 0 on buses no
// source reaches), a source's internal nodes at its EMF. Throws std::invalid_argument naming
// a bus node the power flow does not have.
std::vector<std::complex<double>> steady_state_phasors(const CircuitDescription& circuit,
                                                       const powerflow::PowerFlowResult& solution);

}  // namespace nmg::feeder
