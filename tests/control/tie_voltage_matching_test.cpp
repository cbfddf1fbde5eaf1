// Tie voltage matching (ANSI 25A's voltage matching, an addition to the paper)
// and the voltage check across the breaker, against closed-form answers of a
// linear tie model: each side's voltage moves one for one with its own trim.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <vector>

#include "nmg/control/relay_logic.h"
#include "nmg/control/tie_voltage_matching.h"

namespace nmg::control {
namespace {

constexpr double kH = 0.0111;  // the paper's control step, s

// Two one-IBR islands whose tie ends stand at 1 + offset + trim: the sides
// see each other's voltage, each integrates half the mismatch.
struct TwoIslands {
  double offset_a = 0.0, offset_b = 0.0;
  double u_a = 0.0, u_b = 0.0;
  double v_a() const { return 1.0 + offset_a + u_a; }
  double v_b() const { return 1.0 + offset_b + u_b; }
  void step(const TieVoltageMatchingParams& p) {
    const std::array<TieSides, 1> seen_by_a{{{v_a(), v_b()}}}, seen_by_b{{{v_b(), v_a()}}};
    const double next_a = tie_trim_step(p, u_a, seen_by_a, kH);
    u_b = tie_trim_step(p, u_b, seen_by_b, kH);
    u_a = next_a;
  }
};

TEST(ControlTieMatching, MismatchDecaysGeometricallyAtRateK) {
  // Per step the two half-corrections close k h of the mismatch: e_n = e_0 (1 - k h)^n,
  // the forward-Euler image of e_0 exp(-k t).
  TieVoltageMatchingParams p;
  TwoIslands t{.offset_a = -0.02, .offset_b = 0.02};
  const double e0 = t.v_b() - t.v_a();
  for (int n = 1; n <= 60; ++n) {
    t.step(p);
    EXPECT_NEAR(t.v_b() - t.v_a(), e0 * std::pow(1.0 - p.gain_per_s * kH, n), 1e-15) << n;
  }
  EXPECT_NEAR(t.u_a + t.u_b, 0.0, 1e-15);  // symmetric: the common mode does not move
  EXPECT_LT(std::abs(t.v_b() - t.v_a()), 0.1 * std::abs(e0));  // 0.67 s = 3.3 time constants
}

TEST(ControlTieMatching, TrimsSaturateAtTheLimitAndLeaveTheRest) {
  TieVoltageMatchingParams p;
  TwoIslands t{.offset_a = -0.04, .offset_b = 0.04};  // 8 %: more than two trims can cover
  for (int n = 0; n < 1000; ++n) t.step(p);
  EXPECT_DOUBLE_EQ(t.u_a, p.max_trim_fraction);
  EXPECT_DOUBLE_EQ(t.u_b, -p.max_trim_fraction);
  EXPECT_NEAR(t.v_b() - t.v_a(), 0.08 - 2.0 * p.max_trim_fraction, 1e-12);
}

TEST(ControlTieMatching, AChainOfThreeIslandsMatchesBothTies) {
  // MG1 - MG2 - MG3 (a tree): MG2 sees both ties. Each tie's two half-corrections
  // cancel in the sum of the trims, so u1 + u2 + u3 stays 0; the fixed point has
  // both mismatches zero: every tie end at 1 + mean(offset).
  TieVoltageMatchingParams p;
  const std::array<double, 3> offset{0.01, -0.01, 0.02};
  std::array<double, 3> u{0.0, 0.0, 0.0};
  for (int n = 0; n < 3000; ++n) {
    std::array<double, 3> v;
    for (int i = 0; i < 3; ++i) v[i] = 1.0 + offset[i] + u[i];
    const std::array<TieSides, 1> mg1{{{v[0], v[1]}}}, mg3{{{v[2], v[1]}}};
    const std::array<TieSides, 2> mg2{{{v[1], v[0]}, {v[1], v[2]}}};
    u = {tie_trim_step(p, u[0], mg1, kH), tie_trim_step(p, u[1], mg2, kH), tie_trim_step(p, u[2], mg3, kH)};
  }
  // Equal voltages with a zero-sum trim: common V = 1 + mean(offset).
  const double common = 1.0 + (offset[0] + offset[1] + offset[2]) / 3.0;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(1.0 + offset[i] + u[i], common, 1e-9) << i;
}

TEST(ControlTieMatching, DeadSideOrNoOpenTieReleasesTheTrim) {
  TieVoltageMatchingParams p;
  const std::array<TieSides, 1> dead{{{1.0, 0.2}}};  // the far side not energized yet
  double u = 0.02;
  for (int n = 1; n <= 100; ++n) {
    u = tie_trim_step(p, u, dead, kH);
    EXPECT_NEAR(u, 0.02 * std::exp(-n * kH / p.release_s), 1e-15) << n;
  }
  EXPECT_NEAR(tie_trim_step(p, 0.02, {}, kH), 0.02 * std::exp(-kH / p.release_s), 1e-15);
}

TEST(ControlTieMatching, DisabledGivesNoTrim) {
  TieVoltageMatchingParams p;
  p.enabled = false;
  const std::array<TieSides, 1> tie{{{0.97, 1.01}}};
  EXPECT_EQ(tie_trim_step(p, 0.01, tie, kH), 0.0);
}

// The unbalance matching: the same law on the complex V2/V1 of each side. Linear
// model: a side's unbalance is its own offset plus its IBR's reference.
struct TwoUnbalancedIslands {
  std::complex<double> offset_a{}, offset_b{}, n_a{}, n_b{};
  std::complex<double> u_a() const { return offset_a + n_a; }
  std::complex<double> u_b() const { return offset_b + n_b; }
  void step(const TieVoltageMatchingParams& p) {
    const std::array<TieSides, 1> seen_by_a{{{1.0, 1.0, u_a(), u_b()}}}, seen_by_b{{{1.0, 1.0, u_b(), u_a()}}};
    const std::complex<double> next_a = tie_unbalance_step(p, n_a, seen_by_a, kH);
    n_b = tie_unbalance_step(p, n_b, seen_by_b, kH);
    n_a = next_a;
  }
};

TEST(ControlTieUnbalanceMatching, ComplexMismatchDecaysGeometricallyAtRateK) {
  // The 72-76 tie of the main job: V2/V1 of the sides 4.8 % apart at 156 deg.
  TieVoltageMatchingParams p;
  TwoUnbalancedIslands t{.offset_a = {0.02, -0.01}, .offset_b = {-0.023, 0.0095}};
  const std::complex<double> e0 = t.u_b() - t.u_a();
  for (int n = 1; n <= 60; ++n) {
    t.step(p);
    const std::complex<double> expected = e0 * std::pow(1.0 - p.gain_per_s * kH, n);
    EXPECT_NEAR(std::abs(t.u_b() - t.u_a() - expected), 0.0, 1e-15) << n;
  }
  EXPECT_NEAR(std::abs(t.n_a + t.n_b), 0.0, 1e-15);  // each side moves half, opposite ways
}

TEST(ControlTieUnbalanceMatching, ReferenceSaturatesAtTheLimitKeepingItsDirection) {
  TieVoltageMatchingParams p;
  TwoUnbalancedIslands t{.offset_a = {0.0, 0.05}, .offset_b = {0.0, -0.05}};  // 10 % apart
  for (int n = 0; n < 1000; ++n) t.step(p);
  EXPECT_NEAR(std::abs(t.n_a), p.max_unbalance_trim, 1e-15);
  EXPECT_NEAR(std::arg(t.n_a), -std::numbers::pi / 2.0, 1e-12);  // toward the far side's -j
  EXPECT_NEAR(std::abs(t.u_b() - t.u_a()), 0.10 - 2.0 * p.max_unbalance_trim, 1e-12);
}

TEST(ControlTieUnbalanceMatching, OffWithMatchingOrUnbalanceOffAndReleasedWithoutALiveTie) {
  TieVoltageMatchingParams p;
  const std::array<TieSides, 1> tie{{{1.0, 1.0, {0.01, 0.0}, {-0.01, 0.0}}}};
  EXPECT_NE(tie_unbalance_step(p, {}, tie, kH), std::complex<double>{});
  p.match_unbalance = false;
  EXPECT_EQ(tie_unbalance_step(p, {0.01, 0.0}, tie, kH), std::complex<double>{});
  p.match_unbalance = true;
  p.enabled = false;
  EXPECT_EQ(tie_unbalance_step(p, {0.01, 0.0}, tie, kH), std::complex<double>{});
  p.enabled = true;
  const std::array<TieSides, 1> dead{{{1.0, 0.2, {0.01, 0.0}, {}}}};
  const std::complex<double> n0{0.01, -0.02};
  EXPECT_NEAR(std::abs(tie_unbalance_step(p, n0, dead, kH) - n0 * std::exp(-kH / p.release_s)), 0.0, 1e-15);
}

// The voltage check across the breaker gates the Fig. 4 latch.
RelayLogicOutputs relay_with_tie(double dv_pu, double limit) {
  RelayLogicParams params;
  params.max_tie_voltage_difference = limit;
  const RelaySideSync sides[2] = {{1, true, SampleAge{true, false, 11'100'000}},
                                  {2, true, SampleAge{true, false, 11'100'000}}};
  return relay_logic_step(params, BreakerLatchState{}, {sides, false, dv_pu});
}

TEST(ControlTieVoltageCheck, BlocksTheCloseAboveTheLimitOnly) {
  EXPECT_FALSE(relay_with_tie(0.021, 0.02).close_command);
  EXPECT_FALSE(relay_with_tie(-0.021, 0.02).close_command);
  EXPECT_TRUE(relay_with_tie(0.019, 0.02).close_command);
  EXPECT_TRUE(relay_with_tie(-0.019, 0.02).close_command);
  EXPECT_TRUE(relay_with_tie(0.05, 0.0).close_command);  // 0: off, the paper's scheme
  // A plant without side voltages (NaN) cannot refuse.
  EXPECT_TRUE(relay_with_tie(std::numeric_limits<double>::quiet_NaN(), 0.02).close_command);
}

}  // namespace
}  // namespace nmg::control
