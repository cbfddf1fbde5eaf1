#pragma once
// Amplitude-invariant Clarke and Park transforms: a balanced set of peak V at angle
// theta_v maps to alpha + j beta = V exp(j theta_v), and in a frame at angle theta to
// d + j q = V exp(j (theta_v - theta)). The zero sequence drops out.

#include <cmath>
#include <numbers>

#include "nmg/emt/types.hpp"

namespace nmg::inverter {

/// A space vector: alpha-beta or d-q components.
struct Vec2 {
  double x = 0.0;
  double y = 0.0;

  Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
  double norm() const { return std::hypot(x, y); }
};

inline Vec2 clarke(const emt::Vec<3>& abc) {
  constexpr double inv_sqrt3 = 1.0 / std::numbers::sqrt3;
  return {(2.0 * abc[0] - abc[1] - abc[2]) / 3.0, inv_sqrt3 * (abc[1] - abc[2])};
}

inline emt::Vec<3> inverse_clarke(Vec2 ab) {
  constexpr double half_sqrt3 = 0.5 * std::numbers::sqrt3;
  return {ab.x, -0.5 * ab.x + half_sqrt3 * ab.y, -0.5 * ab.x - half_sqrt3 * ab.y};
}

/// Rotation of an alpha-beta vector into the frame at theta (cos, sin precomputed).
inline Vec2 to_frame(Vec2 ab, double cos_theta, double sin_theta) {
  return {ab.x * cos_theta + ab.y * sin_theta, -ab.x * sin_theta + ab.y * cos_theta};
}

inline Vec2 from_frame(Vec2 dq, double cos_theta, double sin_theta) {
  return {dq.x * cos_theta - dq.y * sin_theta, dq.x * sin_theta + dq.y * cos_theta};
}

/// Angle wrapped into (-pi, pi].
inline double wrap_to_pi(double angle_rad) {
  constexpr double two_pi = 2.0 * std::numbers::pi;
  double wrapped = std::remainder(angle_rad, two_pi);
  if (wrapped <= -std::numbers::pi) wrapped += two_pi;
  return wrapped;
}

}  // namespace nmg::inverter
