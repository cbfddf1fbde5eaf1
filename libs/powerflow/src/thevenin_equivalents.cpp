#include "thevenin_equivalents.hpp"

namespace nmg::powerflow::detail {

TheveninEquivalents::TheveninEquivalents(const network::Network& network)
    : model_(build_nodal_model(network, /*constant_impedance_loads=*/true)),
      lu_(model_.y, kNodalMinRcond),
      open_circuit_volt_(model_.source_current) {
  lu_.solve(open_circuit_volt_);
}

int TheveninEquivalents::unknown(std::size_t bus, int node) const {
  const auto it = model_.index.find({bus, node});
  return it == model_.index.end() ? -1 : it->second;
}

Eigen::VectorXcd TheveninEquivalents::open_circuit_volt(const std::vector<int>& unknowns) const {
  Eigen::VectorXcd v(static_cast<Eigen::Index>(unknowns.size()));
  for (std::size_t i = 0; i < unknowns.size(); ++i)
    v(static_cast<Eigen::Index>(i)) = open_circuit_volt_[static_cast<std::size_t>(unknowns[i])];
  return v;
}

Eigen::MatrixXcd TheveninEquivalents::impedance_ohm(const std::vector<int>& unknowns) {
  const auto n = static_cast<Eigen::Index>(unknowns.size());
  Eigen::MatrixXcd z(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    // Column j of Y^-1: the voltages a unit current injected at unknown j produces.
    column_.assign(model_.nodes.size(), Complex{});
    column_[static_cast<std::size_t>(unknowns[static_cast<std::size_t>(j)])] = 1.0;
    lu_.solve(column_);
    for (Eigen::Index i = 0; i < n; ++i) z(i, j) = column_[static_cast<std::size_t>(unknowns[static_cast<std::size_t>(i)])];
  }
  return z;
}

}  // namespace nmg::powerflow::detail
