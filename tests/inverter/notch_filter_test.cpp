// The unbalance notch against the analytic response of its continuous prototype.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "nmg/inverter/notch_filter.hpp"

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kSample = 60e-6;  // the meter's sample period at a 20 us EMT step

// Amplitude of the filter's steady response to a unit sine at f_hz (last 0.1 s of 1 s).
double measured_gain(double f_hz, double notch_hz, double quality) {
  nmg::inverter::NotchFilter n(notch_hz, quality, kSample);
  double peak = 0.0;
  const int steps = static_cast<int>(1.0 / kSample);
  for (int k = 0; k < steps; ++k) {
    const double y = n.step(std::sin(2.0 * kPi * f_hz * k * kSample));
    if (k > steps - static_cast<int>(0.1 / kSample)) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

double analytic_gain(double f_hz, double notch_hz, double quality) {
  const std::complex<double> s(0.0, 2.0 * kPi * f_hz);
  const double w0 = 2.0 * kPi * notch_hz;
  return std::abs((s * s + w0 * w0) / (s * s + s * w0 / quality + w0 * w0));
}

TEST(NotchFilter, RemovesTheTwiceFundamentalRipple) {
  EXPECT_LT(measured_gain(120.0, 120.0, 1.0), 1e-3);
  EXPECT_LT(measured_gain(121.0, 120.0, 1.0), 0.03);  // analytic 0.017
}

TEST(NotchFilter, MatchesItsContinuousPrototypeAwayFromTheNotch) {
  for (double f : {5.0, 15.0, 60.0, 300.0}) {
    EXPECT_NEAR(measured_gain(f, 120.0, 1.0), analytic_gain(f, 120.0, 1.0), 0.01) << f << " Hz";
  }
}

TEST(NotchFilter, PassesDcAndStartsSteadyFromReset) {
  nmg::inverter::NotchFilter n(120.0, 1.0, kSample);
  n.reset(3.5);
  for (int k = 0; k < 1000; ++k) ASSERT_NEAR(n.step(3.5), 3.5, 1e-12);
}

TEST(NotchFilter, ZeroFrequencyIsAPassThrough) {
  nmg::inverter::NotchFilter n(0.0, 1.0, kSample);
  for (double u : {2.0, -7.0, 0.5, 3.0}) EXPECT_EQ(n.step(u), u);
}

}  // namespace
