#pragma once
// Second-order notch H(s) = (s^2 + w0^2) / (s^2 + s w0 / Q + w0^2), discretized by the
// bilinear transform with the notch frequency prewarped, so the digital filter has an
// exact zero at w0 for any sample period. DC gain is 1.
//
// Why the meter needs it: on an unbalanced feeder the PCC voltage has a negative
// sequence, which puts a ripple at twice the fundamental on the instantaneous p and q,
// on |v_alpha-beta| and on the PLL's q error. Read once per control tick (11.1 ms, not a
// multiple of 1/120 s) that ripple aliases to slow, large swings (measured: +-0.1 Hz
// with an 8 s period on the 7-MG NMG) that would keep the sync check from ever passing.
// A steady notch of 0 at 2 f_nom removes it; a low Q keeps it wide enough for the
// frequency to move by a few tenths of a hertz.
namespace nmg::inverter {

class NotchFilter {
 public:
  NotchFilter() = default;  // a pass-through
  // notch_hz <= 0: a pass-through.
  NotchFilter(double notch_hz, double quality, double sample_s);

  double step(double u) {
    const double y = b0_ * u + z1_;
    z1_ = b1_ * u - a1_ * y + z2_;
    z2_ = b2_ * u - a2_ * y;
    return y;
  }
  // The state of a constant input y (the output is then y too).
  void reset(double y);

 private:
  double b0_ = 1.0, b1_ = 0.0, b2_ = 0.0, a1_ = 0.0, a2_ = 0.0;
  double z1_ = 0.0, z2_ = 0.0;
};

}  // namespace nmg::inverter
