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

}  // namespace nmg::control
