#pragma once
// Distributed-averaging PI secondary control, paper eqs. (6)-(7):
//   k_i     dOmega_i/dt = -eta_i (omega_i - omega*) - sum_j a_ij (Omega_i - Omega_j)
//   kappa_i de_i/dt     = -xi_i  (V_i - V*)         - sum_j b_ij (Q_i/Q_i^r - Q_j/Q_j^r)
// omega_i and V_i are the droop outputs of eqs. (4)-(5) (the inverter's own
// frequency and voltage, as in Simpson-Porco et al.), Q^r the rated reactive
// power (brief). Discretization: exact ZOH over the control step with the
// sampled inputs held (measured P, Q; neighbour values from the last
// consensus sample), the algebraic path Omega -> omega_i inside the
// integration (d(omega_i - omega*)/dOmega_i = 1, d(V_i - V*)/de_i = 1), so the
// self-terms are integrated exactly for any gain. Rationale in docs/control.md.
#include <span>

#include "nmg/control/neighbour_data.h"
#include "nmg/control/paper_parameters.h"

namespace nmg::control {

struct DapiParams {
  double k_s = brief::kDapiKS;            // k_i, s (brief, Simpson-Porco reproduction)
  double eta = brief::kDapiEta;           // eta_i, dimensionless (brief)
  double kappa_s = brief::kDapiKappaS;    // kappa_i, s (brief, chosen)
  double xi = paper::kXi;                 // xi_i, dimensionless (Table II)
  double a_gain = paper::kEdgeGainA;      // scales a_ij in {0,1}, dimensionless (Table II)
  double b_gain_v = paper::kEdgeGainBV;   // scales b_ij in {0,1}, V per unit Q ratio (Table II, SI)
};

struct DapiState {
  double omega_secondary_rad_s = 0.0;  // Omega_i
  double e_v = 0.0;                    // e_i
};

struct DapiInputs {
  double omega_error_rad_s = 0.0;  // omega_i - omega* from eq. (4) at the current state
  double v_error_v = 0.0;          // V_i - V* from eq. (5) at the current state
  double q_ratio = 0.0;            // Q_i / Q_i^r
  std::span<const NeighbourTerm> omega_secondary;  // Omega_j, weight a_ij
  std::span<const NeighbourTerm> q_ratio_neighbours;  // Q_j / Q_j^r, weight b_ij
};

// The state one control step of h_s later.
DapiState dapi_step(const DapiParams& params, const DapiState& state, const DapiInputs& in,
                    double h_s);

}  // namespace nmg::control
