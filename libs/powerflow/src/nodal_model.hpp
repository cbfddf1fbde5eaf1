// The network as nodal equations: one unknown per energized bus node-phase, the constant part
// of Y (every element, loads at their rated-voltage admittance), the sources' Norton currents,
// and the load pieces whose own model the iteration corrects for (the network outlives it).
#pragma once

#include "nmg/network/network.hpp"

#include <Eigen/SparseCore>

#include <complex>
#include <map>
#include <string>
#include <vector>

namespace nmg::powerflow::detail {

using Complex = std::complex<double>;

struct NodeInfo {
  std::size_t bus = 0;  // index into Network::buses
  int node = 0;
  double base_ln_volt = 0.0;
};

// A load piece between two unknowns (-1 = ground).
struct LoadTerm {
  int from = -1;
  int to = -1;
  Complex s_va;          // at rated voltage
  double v_rated_v = 0.0;
  const network::Load* load = nullptr;  // its model and voltage band (load_models.hpp)
  Complex y_nominal;     // conj(S) / V^2, already in Y
};

struct NodalModel {
  std::vector<NodeInfo> nodes;
  std::map<std::pair<std::size_t, int>, int> index;  // (bus, node) -> unknown
  std::vector<bool> bus_energized;
  Eigen::SparseMatrix<Complex> y;                     // column-major, compressed
  std::vector<Complex> source_current;                // Norton injections
  std::vector<LoadTerm> loads;
};

// Throws std::runtime_error for a network with no source or with a floating node.
NodalModel build_nodal_model(const network::Network& network, bool constant_impedance_loads);

}  // namespace nmg::powerflow::detail
