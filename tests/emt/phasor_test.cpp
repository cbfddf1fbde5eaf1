// The DFT phasor helper against signals with a known fundamental.
#include <gtest/gtest.h>

#include "emt_test_support.hpp"

namespace nmg::emt::test {
namespace {

TEST(FundamentalPhasor, RecoversFundamentalInPresenceOfDcAndHarmonics) {
  const std::complex<double> x1 = std::polar(3.0, 0.7);
  const double t0 = 0.0123;
  std::vector<double> samples;
  for (int k = 0; k < 2 * 800; ++k) {  // two cycles
    const double t = t0 + k * kStep800;
    samples.push_back(0.5 + (x1 * std::polar(1.0, kW60 * t)).real() + 0.4 * std::cos(3 * kW60 * t + 0.2) +
                      0.1 * std::sin(5 * kW60 * t));
  }
  EXPECT_LT(std::abs(fundamental_phasor(samples, t0, kStep800, kF60) - x1), 1e-12);
}

TEST(FundamentalPhasor, RejectsWindowThatIsNotWholeCycles) {
  const std::vector<double> samples(700, 1.0);
  EXPECT_THROW(fundamental_phasor(samples, 0.0, kStep800, kF60), std::invalid_argument);
}

}  // namespace
}  // namespace nmg::emt::test
