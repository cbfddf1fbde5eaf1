#pragma once
// Primary droop with the secondary terms, paper eqs. (4)-(5) (eqs. (2)-(3)
// with Omega = e = 0):
//   omega_i = omega* - m_i (P_i - P_i*) + Omega_i
//   V_i     = V*     - n_i (Q_i - Q_i*) + e_i
// Algebraic: no state. The errors omega_i - omega* and V_i - V* are returned
// as computed from the droop terms, not by subtracting two large numbers.
#include "nmg/control/paper_parameters.h"

namespace nmg::control {

struct DroopParams {
  double m_rad_s_per_w = paper::kDroopMRadSPerW;  // Table II
  double n_v_per_var = paper::kDroopNVPerVar;     // Table II
  double omega_star_rad_s = paper::kOmegaStarRadS;  // Table II, 2 pi 60
};

struct DroopInputs {
  double p_w = 0.0;                    // measured (filtered) active power
  double q_var = 0.0;                  // measured (filtered) reactive power
  double p_star_w = 0.0;               // setpoint P_i*
  double q_star_var = 0.0;             // setpoint Q_i*
  double v_star_v = paper::kVStarPeakV;  // V*, ramped by the soft start
  double omega_secondary_rad_s = 0.0;  // Omega_i (eq. 6)
  double e_v = 0.0;                    // e_i (eq. 7)
};

struct DroopOutputs {
  double omega_rad_s = 0.0;        // omega_i, eq. (4)
  double omega_error_rad_s = 0.0;  // omega_i - omega*
  double v_v = 0.0;                // V_i, eq. (5), peak phase
  double v_error_v = 0.0;          // V_i - V*
};

DroopOutputs droop_step(const DroopParams& params, const DroopInputs& in);

}  // namespace nmg::control
