// Steady-state (phasor, base frequency) power flow of an unbalanced multi-phase network.
//
// Method: fixed-point iteration on the nodal equations with every node-phase explicit
// (OpenDSS's "normal" current-injection scheme). Lines, transformers, capacitors, the sources'
// Norton admittances and every load's admittance at its rated voltage form one complex nodal
// matrix Y, factored once with KLU. Each iteration injects the current by which each load's
// own model (constant PQ, Z or I, wye or delta) differs from that admittance and solves again,
// until no node voltage moves by more than the tolerance. See docs/network.md.
#pragma once

#include "nmg/network/network.hpp"
#include "nmg/network/regulators.hpp"

#include <complex>
#include <filesystem>
#include <string>
#include <vector>

namespace nmg::powerflow {

struct SolveOptions {
  bool constant_impedance_loads = false;  // every load as OpenDSS model 2 (for the EMT steady-state test)
  double tolerance_pu = 1e-10;            // largest voltage change between iterations, pu of the node base
  int max_iterations = 100;
};

struct NodeVoltage {
  std::string bus;
  int node = 0;                      // OpenDSS node number (1, 2, 3 = phases a, b, c)
  std::complex<double> v_volt;       // to ground
  double base_ln_volt = 0.0;         // the bus's nominal line-to-neutral voltage
  bool energized = true;             // false on buses no source reaches (v_volt = 0)
  double magnitude_pu() const;
  double angle_deg() const;
};

// What one source delivers: at its terminal (after its series impedance) and at its EMF.
struct SourcePower {
  std::string name;
  std::complex<double> terminal_va;
  std::complex<double> emf_va;
};

struct PowerFlowResult {
  std::vector<NodeVoltage> voltages;  // bus order of the network, nodes ascending
  int iterations = 0;
  double last_change_pu = 0.0;        // voltage change of the last iteration
  double solve_seconds = 0.0;         // assembly, factorization and iterations
  std::complex<double> source_power_va;  // total power delivered by the sources (at their terminals)
  std::vector<SourcePower> sources;      // per source, in the network's order
  // Voltage of one node; throws std::out_of_range when absent.
  const NodeVoltage& at(const std::string& bus, int node) const;
};

// Solves `network` as given (taps included). Throws std::runtime_error if the network is
// singular (a floating node), ill-conditioned, has no source, or the iteration diverges.
PowerFlowResult solve(const network::Network& network, const SolveOptions& options = {});

// What the CLI (`nmg powerflow FEEDER.dss --taps ... --out file.csv`) asks for.
struct PowerFlowOptions {
  std::filesystem::path feeder;   // OpenDSS master file
  network::TapSteps taps;         // fixed regulator positions (regulators.hpp)
  SolveOptions solve;
};

// Reads the feeder, sets the taps, solves. Throws DssError, std::invalid_argument, std::runtime_error.
PowerFlowResult run_powerflow(const PowerFlowOptions& options);

}  // namespace nmg::powerflow
