#include "nmg/control/consensus_plausibility.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace nmg::control {

std::optional<std::string> implausible(const ConsensusData& c, const ConsensusBounds& b) {
  char why[200];
  const double values[] = {c.omega_secondary_rad_s, c.q_ratio, c.theta_rad, c.omega_rad_s,
                           c.p_star_islanded_w, c.q_star_islanded_var, c.s_rated_va};
  for (double v : values) {
    if (!std::isfinite(v)) return std::string("a non-finite value");
  }
  const auto over = [&](const char* what, double value, double limit, const char* unit) {
    std::snprintf(why, sizeof why, "%s %g %s is past its bound %g %s", what, value, unit, limit, unit);
    return std::string(why);
  };
  if (std::abs(c.omega_secondary_rad_s) > b.max_abs_omega_secondary_rad_s)
    return over("|Omega|", std::abs(c.omega_secondary_rad_s), b.max_abs_omega_secondary_rad_s, "rad/s");
  const double deviation = std::abs(c.omega_rad_s / b.omega_star_rad_s - 1.0);
  if (deviation > b.max_frequency_deviation)
    return over("PCC frequency deviation", 100.0 * deviation, 100.0 * b.max_frequency_deviation, "%");
  if (std::abs(c.q_ratio) > b.max_abs_q_ratio) return over("|Q/Q*|", std::abs(c.q_ratio), b.max_abs_q_ratio, "");
  // The PCC angle is sent wrapped to [-pi, pi] (the PLL's offset, inverter/pcc_meter.cpp).
  if (std::abs(c.theta_rad) > std::numbers::pi) return over("|theta|", std::abs(c.theta_rad), std::numbers::pi, "rad");
  // The rating is the sender's nameplate, which never changes; it weighs the power sharing
  // (participation.cpp), so any other value is a lie.
  if (c.s_rated_va != b.s_rated_va) {
    std::snprintf(why, sizeof why, "rating %g VA is not the sender's %g VA", c.s_rated_va, b.s_rated_va);
    return std::string(why);
  }
  if (std::abs(c.p_star_islanded_w) > b.s_rated_va)
    return over("|P*|", std::abs(c.p_star_islanded_w), b.s_rated_va, "W");
  if (std::abs(c.q_star_islanded_var) > b.s_rated_va)
    return over("|Q*|", std::abs(c.q_star_islanded_var), b.s_rated_va, "var");
  return std::nullopt;
}

}  // namespace nmg::control
