#pragma once
// Sine-triangle PWM of one two-level leg, resolved inside an EMT step.
//
// The carrier c(t) is a triangle between -1 and +1 with period T, at +1 at t = 0,
// falling to -1 at T/2. The leg is on the positive rail while m > c(t). Because c is
// piecewise linear, the time the leg spends on the positive rail in [0, t] has a closed
// form for a modulation m held over the interval:
//   u = (t mod T) / T,  H(u) = max(0, u - (1-m)/4)                    for u <= 1/2,
//                        H(u) = (1+m)/4 + max(0, min(u, (3+m)/4) - 1/2)  for u > 1/2,
//   on-time(0, t) = T (floor(t/T) (1+m)/2 + H(u)).
// The on-time over a step [t0, t1] is the difference, with the whole periods counted as
// an integer so that nothing cancels at large t. Both crossing instants of each carrier
// slope inside the step are thereby accounted for exactly: the step average of the
// switched leg voltage is exact to round-off, whatever the ratio of step and period.

namespace nmg::inverter {

class TriangleCarrier {
 public:
  explicit TriangleCarrier(double carrier_hz);

  double period_s() const { return period_s_; }
  /// Carrier value at t (for tests and plots).
  double value(double t_s) const;
  /// A step [t0, t1] located on the carrier: whole periods between its ends and their phases.
  /// It does not depend on the modulation, so the legs of one bridge share it.
  struct Step {
    double whole_periods;  // floor(t1 / T) - floor(t0 / T)
    double u0, u1;         // phases of t0 and t1 in [0, 1]
    double length_s;       // t1 - t0
  };
  Step locate(double t0_s, double t1_s) const;
  /// Fraction of [t0, t1] (t1 > t0) during which the leg is on the positive rail, for a
  /// modulation m held over the interval (clamped to [-1, 1]).
  double on_fraction(double m, double t0_s, double t1_s) const { return on_fraction(m, locate(t0_s, t1_s)); }
  double on_fraction(double m, const Step& step) const;

 private:
  double period_s_;
};

}  // namespace nmg::inverter
