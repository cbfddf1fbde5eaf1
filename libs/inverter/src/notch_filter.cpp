#include "nmg/inverter/notch_filter.hpp"

#include <cmath>
#include <numbers>

namespace nmg::inverter {

NotchFilter::NotchFilter(double notch_hz, double quality, double sample_s) {
  if (notch_hz <= 0.0) return;
  // Bilinear s = K (z - 1) / (z + 1) with K chosen so that w0 maps exactly.
  const double w0 = 2.0 * std::numbers::pi * notch_hz;
  const double k = w0 / std::tan(0.5 * w0 * sample_s);
  const double k2 = k * k, w02 = w0 * w0, kw = k * w0 / quality;
  const double a0 = k2 + kw + w02;
  b0_ = (k2 + w02) / a0;
  b1_ = 2.0 * (w02 - k2) / a0;
  b2_ = b0_;  // symmetric numerator: zeros on the unit circle at +-w0
  a1_ = b1_;
  a2_ = (k2 - kw + w02) / a0;
}

void NotchFilter::reset(double y) {
  // Steady state of the transposed direct form II with u = y: y = b0 u + z1,
  // z2 = b0 u - a2 y, z1 = b1 u - a1 y + z2.
  z2_ = (b2_ - a2_) * y;
  z1_ = (b1_ - a1_) * y + z2_;
}

}  // namespace nmg::inverter
