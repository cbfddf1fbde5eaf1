#include "nmg/inverter/reference_angle.hpp"

#include <cmath>
#include <numbers>

#include "nmg/inverter/dq_transform.hpp"

namespace nmg::inverter {

void ReferenceAngle::set(double omega_rad_s, double delta_rad, double t_s) {
  omega_rad_s_ = omega_rad_s;
  delta_rad_ = wrap_to_pi(delta_rad);
  t_cmd_s_ = t_s;
}

double ReferenceAngle::nominal_angle_rad(double t_s) const {
  return wrap_to_pi(std::fmod(omega_nom_rad_s_ * t_s, 2.0 * std::numbers::pi));
}

double ReferenceAngle::angle_rad(double t_s) const { return wrap_to_pi(offset_rad(t_s) + nominal_angle_rad(t_s)); }

}  // namespace nmg::inverter
