#pragma once
// A breaker relay's phase overcurrent protection (ANSI 51 inverse time, 50/51DT
// definite time), evaluated once per control tick on the largest pole RMS current
// the plant measured over the last cycle.
//
// Inverse time: t(M) = TD * (A / (M^p - 1) + B), M = I / I_pickup > 1, with the
// constants of IEC 60255-151 (B = 0) or IEEE C37.112-2018. Under a current that
// changes, the element integrates like a digital relay's disk emulation: progress
// grows by dt / t(M) each evaluation while M > 1 and it trips at 1. Below pickup it
// resets at once (the instantaneous reset digital relays offer; the electromechanical
// disk's slow reset of C37.112 is not modelled: after a trip the breaker is open and
// the current zero, so reset timing matters only for intermittent faults).
// Definite time: the current above its own pickup for the whole delay.
#include <optional>

#include "nmg/control/units.h"

namespace nmg::control {

enum class InverseCurve {
  iec_standard_inverse,   // A 0.14,  p 0.02
  iec_very_inverse,       // A 13.5,  p 1
  iec_extremely_inverse,  // A 80,    p 2
  ieee_moderately_inverse,  // A 0.0515, p 0.02, B 0.114
  ieee_very_inverse,        // A 19.61,  p 2,    B 0.491
  ieee_extremely_inverse,   // A 28.2,   p 2,    B 0.1217
};

struct CurveConstants {
  double a = 0.0, p = 0.0, b = 0.0;
};
CurveConstants curve_constants(InverseCurve curve);

struct OvercurrentParams {
  double pickup_a = 0.0;  // 51: RMS, A; 0 or less: the element is off
  InverseCurve curve = InverseCurve::iec_standard_inverse;
  double time_dial = 0.1;  // TMS (IEC) or TD (IEEE)
  // 50/51DT: unset pickup, no definite-time element.
  std::optional<double> definite_pickup_a;
  Nanoseconds definite_delay_ns = 0;
};

// Operating time of the inverse element at a constant current, s; +inf at or below pickup.
double inverse_operate_time_s(const OvercurrentParams& p, double current_a);

struct OvercurrentState {
  double inverse_progress = 0.0;  // 0 .. 1: trips at 1
  Nanoseconds definite_held_ns = 0;
  bool definite_holding = false;
};

struct OvercurrentResult {
  OvercurrentState next;
  bool picked_up = false;  // either element above its pickup
  bool trip = false;       // either element operated
};

// elapsed_ns: the time since the previous evaluation (one control period).
OvercurrentResult overcurrent_step(const OvercurrentParams& p, const OvercurrentState& s, double current_a,
                                   Nanoseconds elapsed_ns);

}  // namespace nmg::control
