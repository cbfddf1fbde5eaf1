#include "nmg/control/tie_voltage_matching.h"

#include <algorithm>
#include <cmath>

namespace nmg::control {

namespace {

// Limits x to |x| <= limit, keeping its direction.
double limited(double x, double limit) { return std::clamp(x, -limit, limit); }
std::complex<double> limited(std::complex<double> x, double limit) {
  const double r = std::abs(x);
  return r > limit ? x * (limit / r) : x;
}

// One step of the law for either quantity: integrate half the far-minus-own
// mismatch over the live open ties, or release toward 0 when there are none.
template <class T>
T matching_step(const TieVoltageMatchingParams& params, T value, std::span<const TieSides> open_ties, double h_s,
                T TieSides::*own, T TieSides::*far, double limit) {
  T mismatch{};
  bool matching = false;
  for (const TieSides& t : open_ties) {
    if (t.own_pu < params.live_side_pu || t.far_pu < params.live_side_pu) continue;
    mismatch += t.*far - t.*own;
    matching = true;
  }
  if (!matching) return params.release_s > 0.0 ? value * std::exp(-h_s / params.release_s) : T{};
  return limited(value + 0.5 * params.gain_per_s * h_s * mismatch, limit);
}

}  // namespace

double tie_trim_step(const TieVoltageMatchingParams& params, double trim_fraction,
                     std::span<const TieSides> open_ties, double h_s) {
  if (!params.enabled) return 0.0;
  return matching_step(params, trim_fraction, open_ties, h_s, &TieSides::own_pu, &TieSides::far_pu,
                       params.max_trim_fraction);
}

std::complex<double> tie_unbalance_step(const TieVoltageMatchingParams& params, std::complex<double> reference,
                                        std::span<const TieSides> open_ties, double h_s) {
  if (!params.enabled || !params.match_unbalance) return {};
  return matching_step(params, reference, open_ties, h_s, &TieSides::own_unbalance, &TieSides::far_unbalance,
                       params.max_unbalance_trim);
}

}  // namespace nmg::control
