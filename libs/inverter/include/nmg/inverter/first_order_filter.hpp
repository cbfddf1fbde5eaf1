#pragma once
// First-order low-pass y' = omega_c (u - y), stepped by exact zero-order hold:
// y(k+1) = a y(k) + (1 - a) u(k), a = exp(-omega_c T). For an input step its samples
// are 1 - exp(-omega_c t_k) exactly, at any sample period.

#include <cmath>

namespace nmg::inverter {

class FirstOrderFilter {
 public:
  FirstOrderFilter() = default;
  FirstOrderFilter(double corner_rad_s, double sample_s) : a_(std::exp(-corner_rad_s * sample_s)) {}

  double step(double u) {
    y_ = a_ * y_ + (1.0 - a_) * u;
    return y_;
  }
  void reset(double y) { y_ = y; }
  double value() const { return y_; }

 private:
  double a_ = 0.0;
  double y_ = 0.0;
};

}  // namespace nmg::inverter
