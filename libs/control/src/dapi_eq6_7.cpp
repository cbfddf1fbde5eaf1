#include "nmg/control/dapi_eq6_7.h"

#include "nmg/control/consensus_sum.h"
#include "nmg/control/zoh_integrator.h"

namespace nmg::control {

namespace {

// Eq. (6) as Omega' = u - lambda Omega with P and Omega_j held:
// omega_i - omega* = c + Omega_i, c = -m (P - P*) = omega_error - Omega_i.
double step_frequency(const DapiParams& p, double omega_sec, const DapiInputs& in, double h_s) {
  const ConsensusSum sum = consensus_sum(omega_sec, in.omega_secondary);
  const double droop_offset = in.omega_error_rad_s - omega_sec;
  const double lambda = (p.eta + p.a_gain * sum.total_weight) / p.k_s;
  const double u = (-p.eta * droop_offset + p.a_gain * sum.neighbour_sum) / p.k_s;
  return zoh_first_order_step(omega_sec, u, lambda, h_s);
}

// Eq. (7) as e' = u - lambda e with Q, Q_j held: V_i - V* = c + e_i.
// The Q-ratio sum does not depend on e within the step (Q is held).
double step_voltage(const DapiParams& p, double e, const DapiInputs& in, double h_s) {
  const ConsensusSum sum = consensus_sum(in.q_ratio, in.q_ratio_neighbours);
  const double droop_offset = in.v_error_v - e;
  const double lambda = p.xi / p.kappa_s;
  const double u = (-p.xi * droop_offset - p.b_gain_v * sum.disagreement) / p.kappa_s;
  return zoh_first_order_step(e, u, lambda, h_s);
}

}  // namespace

DapiState dapi_step(const DapiParams& params, const DapiState& state, const DapiInputs& in,
                    double h_s) {
  return DapiState{step_frequency(params, state.omega_secondary_rad_s, in, h_s),
                   step_voltage(params, state.e_v, in, h_s)};
}

}  // namespace nmg::control
