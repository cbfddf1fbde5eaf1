// Phasor short-circuit study of an unbalanced multi-phase network, in phase coordinates
// (Kersting & Shirek, "Short Circuit Analysis of IEEE Test Feeders", IEEE PES T&D 2012).
//
// Method: the power flow's nodal matrix Y of the network without loads and shunt capacitors
// (the usual short-circuit simplification); prefault voltages = its no-load solution; for each
// bus the Thevenin matrix Z_kk over the bus's phase nodes (those columns of Y^-1, solved with
// the same KLU factorization); then each fault's currents from Z_kk, the prefault voltages and
// the fault's own connection (every faulted phase through r_fault_ohm to a fault point, that
// point grounded for a line-to-ground fault and floating otherwise). See docs/faultstudy.md.
#pragma once

#include "nmg/network/network.hpp"
#include "nmg/network/regulators.hpp"

#include <complex>
#include <filesystem>
#include <string>
#include <vector>

namespace nmg::powerflow {

enum class FaultKind {
  three_phase,     // phases 1, 2, 3 joined, not to ground ("abc")
  line_to_line,    // two phases joined, not to ground
  line_to_ground,  // one phase to ground
};

// One fault at one bus and the current each faulted phase delivers into it.
struct BusFault {
  std::string bus;
  FaultKind kind = FaultKind::three_phase;
  std::vector<int> nodes;                        // the faulted OpenDSS nodes (1, 2, 3), in fault order
  std::vector<std::complex<double>> current_a;   // per node of `nodes`: from the network into the fault
};

// Positive-sequence component of a three-phase fault's currents (phase-1 reference): the
// "symmetrical" three-phase fault current. Throws std::invalid_argument for other faults.
std::complex<double> positive_sequence_a(const BusFault& fault);

struct ShortCircuitOptions {
  double r_fault_ohm = 0.0;  // from each faulted phase to the fault point; 0 = bolted
};

struct ShortCircuitResult {
  std::vector<BusFault> faults;    // bus order of the network; per bus 3ph, then LL, then SLG
  std::size_t buses_studied = 0;   // energized buses (a bus no source reaches has no fault current)
  double solve_seconds = 0.0;
};

// The network the study solves: `network` without its loads and shunt capacitors, and without
// bus nodes that only those touched. Lines (with their charging), transformers and regulators
// at their taps, and the sources' Thevenin impedances stay.
network::Network short_circuit_network(const network::Network& network);

// Every fault type at every energized bus: 3ph where phases 1-3 are all present, LL for each
// pair of present phases (1-2, 2-3, 3-1), SLG for each present phase. Throws std::runtime_error
// for the power flow's reasons (no source, floating node, ill-conditioned matrix) and
// std::invalid_argument for a negative fault resistance.
ShortCircuitResult short_circuit_study(const network::Network& network, const ShortCircuitOptions& options = {});

// What the CLI (`nmg faultstudy FEEDER.dss --taps ... --out faults.csv`) asks for.
struct FaultStudyOptions {
  std::filesystem::path feeder;  // OpenDSS master file
  network::TapSteps taps;        // fixed regulator positions (regulators.hpp)
  ShortCircuitOptions study;
};

// Reads the feeder, sets the taps, runs the study. Throws DssError, std::invalid_argument,
// std::runtime_error.
ShortCircuitResult run_faultstudy(const FaultStudyOptions& options);

}  // namespace nmg::powerflow
