#include "nmg/control/overcurrent_50_51.h"

#include <cmath>
#include <limits>

namespace nmg::control {

CurveConstants curve_constants(InverseCurve curve) {
  switch (curve) {
    case InverseCurve::iec_standard_inverse: return {0.14, 0.02, 0.0};
    case InverseCurve::iec_very_inverse: return {13.5, 1.0, 0.0};
    case InverseCurve::iec_extremely_inverse: return {80.0, 2.0, 0.0};
    case InverseCurve::ieee_moderately_inverse: return {0.0515, 0.02, 0.114};
    case InverseCurve::ieee_very_inverse: return {19.61, 2.0, 0.491};
    case InverseCurve::ieee_extremely_inverse: return {28.2, 2.0, 0.1217};
  }
  return {};
}

double inverse_operate_time_s(const OvercurrentParams& p, double current_a) {
  if (!(p.pickup_a > 0.0) || !(current_a > p.pickup_a)) return std::numeric_limits<double>::infinity();
  const CurveConstants c = curve_constants(p.curve);
  return p.time_dial * (c.a / (std::pow(current_a / p.pickup_a, c.p) - 1.0) + c.b);
}

OvercurrentResult overcurrent_step(const OvercurrentParams& p, const OvercurrentState& s, double current_a,
                                   Nanoseconds elapsed_ns) {
  OvercurrentResult out;
  const double t_inverse = inverse_operate_time_s(p, current_a);
  if (std::isfinite(t_inverse)) {
    out.picked_up = true;
    out.next.inverse_progress = s.inverse_progress + to_seconds(elapsed_ns) / t_inverse;
  }
  if (p.definite_pickup_a && current_a > *p.definite_pickup_a) {
    out.picked_up = true;
    out.next.definite_holding = true;
    out.next.definite_held_ns = s.definite_holding ? s.definite_held_ns + elapsed_ns : 0;
  }
  out.trip = out.next.inverse_progress >= 1.0 ||
             (out.next.definite_holding && out.next.definite_held_ns >= p.definite_delay_ns);
  return out;
}

}  // namespace nmg::control
