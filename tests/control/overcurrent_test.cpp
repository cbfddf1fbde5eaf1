// The relay's overcurrent elements against the curves' published operating times
// (IEC 60255-151 and IEEE C37.112 tables at TMS/TD 1), and the disk emulation's
// integral under a current that changes.
#include <gtest/gtest.h>

#include <cmath>

#include "nmg/control/overcurrent_50_51.h"

namespace nmg::control {
namespace {

constexpr Nanoseconds kTick = 11'100'000;

OvercurrentParams curve(InverseCurve c, double dial) {
  OvercurrentParams p;
  p.pickup_a = 100.0;
  p.curve = c;
  p.time_dial = dial;
  return p;
}

// Evaluations until the trip at a constant current; -1 if none within max_ticks.
int ticks_to_trip(const OvercurrentParams& p, double current_a, int max_ticks = 100000) {
  OvercurrentState s;
  for (int k = 1; k <= max_ticks; ++k) {
    const OvercurrentResult r = overcurrent_step(p, s, current_a, kTick);
    if (r.trip) return k;
    s = r.next;
  }
  return -1;
}

TEST(ControlOvercurrent, InverseCurvesGiveThePublishedOperatingTimes) {
  // Published at TMS / TD 1 (values rounded as the tables give them).
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::iec_standard_inverse, 1.0), 1000.0), 2.97, 0.005);
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::iec_very_inverse, 1.0), 1000.0), 1.50, 0.005);
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::iec_extremely_inverse, 1.0), 1000.0), 0.808, 0.0005);
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::ieee_moderately_inverse, 1.0), 500.0), 1.688, 0.001);
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::ieee_very_inverse, 1.0), 500.0), 1.308, 0.001);
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::ieee_extremely_inverse, 1.0), 500.0), 1.297, 0.001);
  // The dial scales the time; at or below pickup nothing operates.
  EXPECT_NEAR(inverse_operate_time_s(curve(InverseCurve::iec_standard_inverse, 0.1), 1000.0), 0.297, 0.0005);
  EXPECT_TRUE(std::isinf(inverse_operate_time_s(curve(InverseCurve::iec_standard_inverse, 1.0), 100.0)));
}

TEST(ControlOvercurrent, AConstantCurrentTripsAtTheCurveTimeToOneTick) {
  for (const InverseCurve c : {InverseCurve::iec_standard_inverse, InverseCurve::ieee_very_inverse}) {
    const OvercurrentParams p = curve(c, 0.2);
    for (const double i : {150.0, 300.0, 1200.0}) {
      const double t = inverse_operate_time_s(p, i);
      const int ticks = ticks_to_trip(p, i);
      EXPECT_EQ(ticks, static_cast<int>(std::ceil(t / to_seconds(kTick) - 1e-9))) << "at " << i << " A";
    }
  }
  EXPECT_EQ(ticks_to_trip(curve(InverseCurve::iec_standard_inverse, 1.0), 99.0), -1);
}

TEST(ControlOvercurrent, ProgressIsTheIntegralOfOneOverTheOperatingTime) {
  // Half of t(300 A) at 300 A, then 1200 A: the trip comes after half of t(1200 A) more.
  const OvercurrentParams p = curve(InverseCurve::iec_very_inverse, 1.0);
  const double t1 = inverse_operate_time_s(p, 300.0), t2 = inverse_operate_time_s(p, 1200.0);
  const int first = static_cast<int>(std::round(0.5 * t1 / to_seconds(kTick)));
  OvercurrentState s;
  for (int k = 0; k < first; ++k) s = overcurrent_step(p, s, 300.0, kTick).next;
  const double done = first * to_seconds(kTick) / t1;
  int more = 0;
  for (bool trip = false; !trip; ++more) {
    const OvercurrentResult r = overcurrent_step(p, s, 1200.0, kTick);
    trip = r.trip;
    s = r.next;
  }
  EXPECT_EQ(more, static_cast<int>(std::ceil((1.0 - done) * t2 / to_seconds(kTick) - 1e-9)));
}

TEST(ControlOvercurrent, BelowPickupTheInverseElementResetsAtOnce) {
  const OvercurrentParams p = curve(InverseCurve::iec_standard_inverse, 0.1);
  OvercurrentState s;
  for (int k = 0; k < 10; ++k) s = overcurrent_step(p, s, 500.0, kTick).next;
  EXPECT_GT(s.inverse_progress, 0.0);
  const OvercurrentResult r = overcurrent_step(p, s, 50.0, kTick);
  EXPECT_FALSE(r.picked_up);
  EXPECT_EQ(r.next.inverse_progress, 0.0);
}

TEST(ControlOvercurrent, DefiniteTimeTripsAfterItsDelayAboveItsPickup) {
  OvercurrentParams p;  // inverse element off
  p.definite_pickup_a = 400.0;
  p.definite_delay_ns = 5 * kTick;
  EXPECT_EQ(ticks_to_trip(p, 500.0), 6);  // held 0 at the first sample above pickup, 5 ticks at the sixth
  EXPECT_EQ(ticks_to_trip(p, 400.0, 1000), -1);
  // An interruption starts the delay over.
  OvercurrentState s;
  for (int k = 0; k < 5; ++k) s = overcurrent_step(p, s, 500.0, kTick).next;
  s = overcurrent_step(p, s, 100.0, kTick).next;
  EXPECT_FALSE(s.definite_holding);
  EXPECT_FALSE(overcurrent_step(p, s, 500.0, kTick).trip);
}

}  // namespace
}  // namespace nmg::control
