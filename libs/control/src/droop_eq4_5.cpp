#include "nmg/control/droop_eq4_5.h"

namespace nmg::control {

DroopOutputs droop_step(const DroopParams& params, const DroopInputs& in) {
  DroopOutputs out;
  out.omega_error_rad_s = -params.m_rad_s_per_w * (in.p_w - in.p_star_w) + in.omega_secondary_rad_s;
  out.omega_rad_s = params.omega_star_rad_s + out.omega_error_rad_s;
  out.v_error_v = -params.n_v_per_var * (in.q_var - in.q_star_var) + in.e_v;
  out.v_v = in.v_star_v + out.v_error_v;
  return out;
}

}  // namespace nmg::control
