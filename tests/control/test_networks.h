#pragma once
// Small reference networks for the closed-loop tests: one MG per bus, each
// with its IBR (behind a small output impedance) and its load, MGs joined by
// tie lines through breakers. Values at the 480 V inverter level.
#include <complex>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "nmg/control/reference/reference_nmg.h"

namespace nmg::control::testing {

struct MgData {
  double load_p_w = 0.0;
  double load_q_var = 0.0;
  double s_rated_va = 1e6;
};

struct NetworkData {
  // About 1.3 % on 1 MVA / 480 V: the paper's "sufficiently low output
  // impedance", small enough that the PCC stays within the 1 % sync band.
  std::complex<double> output_impedance_ohm{0.001, 0.003};
  // About 0.09 + j0.22 pu on 1 MVA: a short 480 V tie.
  std::complex<double> tie_impedance_ohm{0.02, 0.05};
};

// MG k+1 at bus k; ties[b] is breaker b between two MGs; comm: the
// communication graph. Islanded setpoints = the MG's load (paper Section IV).
reference::ReferenceNmgSpec make_nmg(const std::vector<MgData>& mgs,
                                     const std::vector<std::pair<MgId, MgId>>& ties,
                                     const std::vector<std::pair<MgId, MgId>>& comm,
                                     const NetworkData& data = {});

// Laplacian of an undirected graph over ids 1..n.
Eigen::MatrixXd laplacian(std::size_t n, const std::vector<std::pair<MgId, MgId>>& links);

// Kron reduction written independently of PhasorNetwork: Schur complement of
// the bus block of the full nodal admittance (buses first, then sources).
Eigen::MatrixXcd kron_reduce(const Eigen::MatrixXcd& y_full, Eigen::Index bus_count);

// Full nodal admittance of a make_nmg network with every breaker closed.
Eigen::MatrixXcd full_admittance_all_closed(const reference::PhasorNetworkSpec& spec);

}  // namespace nmg::control::testing
