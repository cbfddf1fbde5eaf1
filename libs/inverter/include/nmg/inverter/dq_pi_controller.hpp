#pragma once
// Vector PI controller in dq with a magnitude limit on its output and back-calculation
// anti-windup, shared by the voltage loop (output: inverter-side current reference,
// limited at the current limit) and the current loop (output: bridge voltage
// reference, limited by the DC link).
//   u = ff + k_p e + x;  y = u limited to |y| <= limit (direction kept);
//   x += T (k_i e + k_aw (y - u)).
// With k_aw = k_i / k_p the integrator tracks the limited output with the PI's own
// integral time, so it stops winding up as soon as the limit is reached and leaves it
// without a long overshoot (tracking time = integral time, Astrom & Hagglund).

#include "nmg/inverter/dq_transform.hpp"

namespace nmg::inverter {

struct DqPiGains {
  double k_p = 0.0;
  double k_i = 0.0;   ///< per second times k_p's unit
  double k_aw = 0.0;  ///< 1/s
};

class DqPiController {
 public:
  DqPiController() = default;
  DqPiController(DqPiGains gains, double sample_s) : g_(gains), sample_s_(sample_s) {}

  /// One sample: error e, feed-forward ff, output magnitude limit.
  Vec2 step(Vec2 e, Vec2 ff, double limit) {
    const Vec2 u = ff + e * g_.k_p + x_;
    const double mag = u.norm();
    limited_ = mag > limit;
    const Vec2 y = limited_ ? u * (limit / mag) : u;
    x_ = x_ + (e * g_.k_i + (y - u) * g_.k_aw) * sample_s_;
    return y;
  }

  bool limited() const { return limited_; }
  Vec2 integral() const { return x_; }
  void set_integral(Vec2 x) { x_ = x; }
  const DqPiGains& gains() const { return g_; }

 private:
  DqPiGains g_{};
  double sample_s_ = 0.0;
  Vec2 x_{};
  bool limited_ = false;
};

}  // namespace nmg::inverter
