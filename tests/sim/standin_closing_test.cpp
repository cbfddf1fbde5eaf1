// The stand-in plant's closing records: angle, slip and voltage difference from the two
// sides' IBRs (worked out here from their commands), the P swing from the coupling law.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "nmg/sim/standin.h"

namespace nmg::sim {
namespace {

constexpr SimTimeNs kPeriod_ns = 10'000'000;

// Three MGs, one IBR each; breaker 1 joins MG1-MG2 (a: MG1), breaker 2 MG2-MG3.
Scenario three_mgs() {
  Scenario s;
  for (std::uint16_t i = 1; i <= 3; ++i) {
    s.microgrids.push_back({i, "MG" + std::to_string(i)});
    s.ibrs.push_back({i, "", i, "", 1e6, std::nullopt, std::nullopt});
  }
  s.breakers = {{1, "b1", 1, 2, false}, {2, "b2", 2, 3, false}};
  return s;
}

TEST(StandinClosing, RecordIsTheSidesAngleSlipAndVoltageAndTheCouplingSwing) {
  const Scenario s = three_mgs();
  StandinPlant plant(s);
  for (const auto& b : s.breakers) plant.set_breaker(b.id, false);
  // IBR1 0.1 Hz fast, 2 % high; IBR2 nominal. Initial angles: 0.1 rad per id.
  const double w1 = kNominalOmega + 2.0 * std::numbers::pi * 0.1;
  plant.apply_command({1, w1, 1.02 * 391.9183588453085, 0.0});
  plant.apply_command({2, kNominalOmega, 391.9183588453085, 0.0});
  plant.apply_command({3, kNominalOmega, 391.9183588453085, 0.0});
  SimTimeNs t = 0;
  for (; t < 5 * kPeriod_ns; t += kPeriod_ns) plant.advance(t, t + kPeriod_ns);
  // theta1 - theta2 = (0.1 - 0.2) rad + (w1 - w) x 50 ms.
  const double angle_rad = -0.1 + (w1 - kNominalOmega) * 0.05;
  const double p1_before = plant.measure(1).p_w;
  plant.set_breaker(1, true);
  double swing1 = 0.0;  // over the periods ending inside the window
  for (; t < 15 * kPeriod_ns; t += kPeriod_ns) {
    plant.advance(t, t + kPeriod_ns);
    if (t + kPeriod_ns <= 5 * kPeriod_ns + kClosingWindowNs) swing1 = std::max(swing1, std::abs(plant.measure(1).p_w - p1_before));
    if (t + kPeriod_ns == 9 * kPeriod_ns) {
      EXPECT_TRUE(plant.take_closing_measurements(false).empty());  // 40 ms into the window
    }
  }
  const std::vector<ClosingMeasurement> got = plant.take_closing_measurements(false);
  ASSERT_EQ(got.size(), 1u);
  const ClosingMeasurement& r = got[0];
  EXPECT_EQ(r.breaker_id, 1);
  EXPECT_EQ(r.close_time_ns, 5 * kPeriod_ns);
  EXPECT_EQ(r.window_ns, kClosingWindowNs);
  for (std::size_t p = 0; p < 3; ++p) {
    EXPECT_NEAR(r.angle_diff_deg[p], angle_rad * 180.0 / std::numbers::pi, 1e-9);
    EXPECT_NEAR(r.voltage_diff_pct[p], 2.0, 1e-9);
  }
  EXPECT_NEAR(r.slip_hz, 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(r.peak_current_a));
  EXPECT_TRUE(std::isnan(r.settled_current_a));
  ASSERT_EQ(r.p_swing_w.size(), 3u);
  EXPECT_EQ(r.p_swing_w[0].first, 1);
  EXPECT_GT(swing1, 0.0);
  EXPECT_DOUBLE_EQ(r.p_swing_w[0].second, swing1);
  EXPECT_DOUBLE_EQ(r.p_swing_w[2].second, 0.0);  // MG3 stays apart
}

TEST(StandinClosing, ReopeningEndsTheWindowAndRunEndingCutsIt) {
  const Scenario s = three_mgs();
  StandinPlant plant(s);
  plant.set_breaker(1, true);
  plant.advance(0, kPeriod_ns);
  plant.advance(kPeriod_ns, 2 * kPeriod_ns);
  plant.set_breaker(1, false);
  plant.set_breaker(2, true);
  plant.advance(2 * kPeriod_ns, 3 * kPeriod_ns);
  std::vector<ClosingMeasurement> got = plant.take_closing_measurements(false);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].breaker_id, 1);
  EXPECT_EQ(got[0].window_ns, 2 * kPeriod_ns);
  got = plant.take_closing_measurements(true);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].breaker_id, 2);
  EXPECT_EQ(got[0].window_ns, kPeriod_ns);
  EXPECT_TRUE(plant.take_closing_measurements(true).empty());
}

}  // namespace
}  // namespace nmg::sim
