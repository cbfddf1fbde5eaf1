#include "nmg/sim/command_plausibility.h"

#include <cmath>
#include <cstdio>

#include "nmg/sim/plant_nominal.h"

namespace nmg::sim {

std::optional<std::string> implausible(const CommandData& c, const CommandLimits& limits) {
  char why[160];
  if (!std::isfinite(c.omega_rad_s) || !std::isfinite(c.v_peak_v) || !std::isfinite(c.delta_rad)) {
    std::snprintf(why, sizeof why, "non-finite reference (omega %g rad/s, v %g V, delta %g rad)", c.omega_rad_s,
                  c.v_peak_v, c.delta_rad);
    return why;
  }
  const double deviation_pct = 100.0 * std::abs(c.omega_rad_s / kNominalOmega - 1.0);
  if (deviation_pct > limits.max_frequency_deviation_pct) {
    std::snprintf(why, sizeof why, "omega %g rad/s is %.3g %% off nominal (limit %g %%)", c.omega_rad_s,
                  deviation_pct, limits.max_frequency_deviation_pct);
    return why;
  }
  // |v|: eq. (5) at the soft start's first tick (V* = 0) commands -n (Q - Q*),
  // a few volts below zero for an MG whose Q* is negative (IBR 6: -10.7 V).
  if (std::abs(c.v_peak_v) > limits.max_voltage_pu * kNominalVPeak) {
    std::snprintf(why, sizeof why, "|v| %g V is over %g V* (%g V)", c.v_peak_v, limits.max_voltage_pu,
                  limits.max_voltage_pu * kNominalVPeak);
    return why;
  }
  const double unbalance = std::hypot(c.unbalance_re, c.unbalance_im);
  if (!std::isfinite(unbalance) || unbalance > limits.max_unbalance_fraction) {
    std::snprintf(why, sizeof why, "unbalance reference |V2/V1| %g is over %g", unbalance,
                  limits.max_unbalance_fraction);
    return why;
  }
  return std::nullopt;
}

}  // namespace nmg::sim
