// What a fault at any node set sees of the network: the open-circuit (prefault) voltages and
// the Thevenin impedance matrix between those nodes, both from one factorization of Y.
#pragma once

#include "klu_solver.hpp"
#include "nodal_model.hpp"

#include <Eigen/Dense>

#include <vector>

namespace nmg::powerflow::detail {

class TheveninEquivalents {
 public:
  // Builds Y of `network` as given (loads included if it has any) and factors it. Throws
  // std::runtime_error for the power flow's reasons (no source, floating node, ill-conditioned).
  explicit TheveninEquivalents(const network::Network& network);

  const NodalModel& model() const { return model_; }
  // Unknown of (bus index, node), -1 when the node is not numbered (bus not energized).
  int unknown(std::size_t bus, int node) const;
  // The no-load solution V = Y^-1 I_sources at the given unknowns.
  Eigen::VectorXcd open_circuit_volt(const std::vector<int>& unknowns) const;
  // Z_kk restricted to the given unknowns: those rows of those columns of Y^-1.
  Eigen::MatrixXcd impedance_ohm(const std::vector<int>& unknowns);

 private:
  NodalModel model_;
  KluComplex lu_;
  std::vector<Complex> open_circuit_volt_;
  std::vector<Complex> column_;  // work vector of one column solve
};

}  // namespace nmg::powerflow::detail
