#pragma once
// Angles are compared modulo 2 pi: a phase difference of 359 deg is -1 deg.
#include <cmath>
#include <numbers>

namespace nmg::control {

// Wraps an angle into (-pi, pi].
inline double wrap_to_pi(double angle_rad) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle_rad, two_pi);  // in [-pi, pi]
  if (wrapped <= -std::numbers::pi) wrapped += two_pi;
  return wrapped;
}

// theta_i - theta_j taken the short way round, in (-pi, pi].
inline double phase_difference(double theta_i_rad, double theta_j_rad) {
  return wrap_to_pi(theta_i_rad - theta_j_rad);
}

// A neighbour's angle, taken age_s ago while it ran at omega_rad_s, brought
// to now: it has advanced by (omega - omega*) age against the nominal frame.
// Exact for a constant frequency; the error grows with the frequency change
// over the sample's age (docs/control.md, "Neighbour angles brought to now").
inline double angle_now(double theta_then_rad, double omega_rad_s, double omega_star_rad_s, double age_s) {
  return wrap_to_pi(theta_then_rad + (omega_rad_s - omega_star_rad_s) * age_s);
}

}  // namespace nmg::control
