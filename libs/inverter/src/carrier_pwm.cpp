#include "nmg/inverter/carrier_pwm.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nmg::inverter {

TriangleCarrier::TriangleCarrier(double carrier_hz) : period_s_(1.0 / carrier_hz) {
  if (!(std::isfinite(carrier_hz) && carrier_hz > 0.0)) throw std::invalid_argument("TriangleCarrier: carrier_hz must be > 0");
}

double TriangleCarrier::value(double t_s) const {
  const double periods = std::floor(t_s / period_s_);
  const double u = (t_s - periods * period_s_) / period_s_;
  return u <= 0.5 ? 1.0 - 4.0 * u : -3.0 + 4.0 * u;
}

namespace {
// On-time within one period, in periods, up to phase u in [0, 1].
double on_time_in_period(double m, double u) {
  if (u <= 0.5) return std::max(0.0, u - 0.25 * (1.0 - m));
  return 0.25 * (1.0 + m) + std::max(0.0, std::min(u, 0.25 * (3.0 + m)) - 0.5);
}
}  // namespace

TriangleCarrier::Step TriangleCarrier::locate(double t0_s, double t1_s) const {
  const double k0 = std::floor(t0_s / period_s_);
  const double k1 = std::floor(t1_s / period_s_);
  // Phases in [0, 1]; floor can land one period off at an exact boundary, clamp keeps H valid.
  return {.whole_periods = k1 - k0,
          .u0 = std::clamp((t0_s - k0 * period_s_) / period_s_, 0.0, 1.0),
          .u1 = std::clamp((t1_s - k1 * period_s_) / period_s_, 0.0, 1.0),
          .length_s = t1_s - t0_s};
}

double TriangleCarrier::on_fraction(double m, const Step& step) const {
  m = std::clamp(m, -1.0, 1.0);
  const double on_periods =
      step.whole_periods * 0.5 * (1.0 + m) + on_time_in_period(m, step.u1) - on_time_in_period(m, step.u0);
  return std::clamp(on_periods * period_s_ / step.length_s, 0.0, 1.0);
}

}  // namespace nmg::inverter
