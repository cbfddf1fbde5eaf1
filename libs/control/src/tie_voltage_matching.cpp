#include "nmg/control/tie_voltage_matching.h"

#include <algorithm>
#include <cmath>

namespace nmg::control {

double tie_trim_step(const TieVoltageMatchingParams& params, double trim_fraction,
                     std::span<const TieSides> open_ties, double h_s) {
  if (!params.enabled) return 0.0;
  double mismatch_pu = 0.0;
  bool matching = false;
  for (const TieSides& t : open_ties) {
    if (t.own_pu < params.live_side_pu || t.far_pu < params.live_side_pu) continue;
    mismatch_pu += t.far_pu - t.own_pu;
    matching = true;
  }
  if (!matching) return params.release_s > 0.0 ? trim_fraction * std::exp(-h_s / params.release_s) : 0.0;
  const double next = trim_fraction + 0.5 * params.gain_per_s * mismatch_pu * h_s;
  return std::clamp(next, -params.max_trim_fraction, params.max_trim_fraction);
}

}  // namespace nmg::control
