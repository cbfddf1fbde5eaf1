// The discretization of eqs. (6)-(8) against closed-form solutions of the
// linear ODEs they integrate over a step with held inputs.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "nmg/control/angle.h"
#include "nmg/control/dapi_eq6_7.h"
#include "nmg/control/dwell_timer.h"
#include "nmg/control/phase_consensus_eq8.h"
#include "nmg/control/zoh_integrator.h"

namespace nmg::control {
namespace {

constexpr double kH = 0.0111;  // control step, s

TEST(ControlDiscretization, ZohStepEqualsExponentialSolution) {
  // x' = u - lambda x: x(t) = u/lambda + (x0 - u/lambda) e^{-lambda t}.
  const double x0 = 3.0, u = -2.0, lambda = 4.0;
  const double exact = u / lambda + (x0 - u / lambda) * std::exp(-lambda * kH);
  // Round-off only: a few ulps of values of order 1.
  EXPECT_NEAR(zoh_first_order_step(x0, u, lambda, kH), exact, 1e-15);
  // lambda = 0 is the pure integrator, exact for a held input.
  EXPECT_DOUBLE_EQ(zoh_first_order_step(x0, u, 0.0, kH), x0 + u * kH);
  // Stiff case: lambda h = 1000 lands on the equilibrium, no overshoot.
  EXPECT_NEAR(zoh_first_order_step(x0, u, 1000.0 / kH, kH), u / (1000.0 / kH), 1e-12);
}

// Frequency DAPI of one IBR with two neighbours whose Omega_j are held and a
// constant droop offset c = -m (P - P*): with omega_i - omega* = c + Omega_i,
// eq. (6) is k Omega' = -eta (c + Omega) - sum_j (Omega - Omega_j), whose
// solution is Omega(t) = Omega_eq + (Omega_0 - Omega_eq) e^{-(eta + 2) t / k},
// Omega_eq = (-eta c + Omega_1 + Omega_2) / (eta + 2).
TEST(ControlDiscretization, DapiFrequencyFollowsClosedFormOverManySteps) {
  const DapiParams params;  // k = 1.7 s, eta = 1 (brief)
  const double c = -0.05, omega_1 = 0.02, omega_2 = -0.01;
  const std::vector<NeighbourTerm> neighbours{{omega_1, 1.0, Freshness::fresh},
                                              {omega_2, 1.0, Freshness::fresh}};
  const double omega_eq = (-params.eta * c + omega_1 + omega_2) / (params.eta + 2.0);
  const double rate = (params.eta + 2.0) / params.k_s;

  DapiState state{0.3, 0.0};
  for (int step = 1; step <= 500; ++step) {
    const DapiInputs in{c + state.omega_secondary_rad_s, state.e_v, 0.0, neighbours, {}};
    state = dapi_step(params, state, in, kH);
    const double t = step * kH;
    const double exact = omega_eq + (0.3 - omega_eq) * std::exp(-rate * t);
    // Exact discretization: only round-off accumulates, ~1e-16 per step.
    ASSERT_NEAR(state.omega_secondary_rad_s, exact, 1e-13) << "step " << step;
  }
}

// Voltage DAPI: kappa e' = -xi (c + e) - b sum_j (r_i - r_j) with Q held:
// e(t) = e_eq + (e_0 - e_eq) e^{-xi t / kappa}, e_eq = -c - b sum_j (r_i - r_j) / xi.
TEST(ControlDiscretization, DapiVoltageFollowsClosedForm) {
  const DapiParams params;  // kappa = 0.1 s, xi = 0.05
  const double c = 2.0, r_i = 0.4;
  const std::vector<NeighbourTerm> neighbours{{0.3, 1.0, Freshness::fresh},
                                              {0.6, 1.0, Freshness::fresh},
                                              {5.0, 1.0, Freshness::stale}};  // must be ignored
  const double disagreement = (r_i - 0.3) + (r_i - 0.6);
  const double e_eq = -c - params.b_gain_v * disagreement / params.xi;
  DapiState state{0.0, 1.0};
  const int steps = 300;
  for (int step = 0; step < steps; ++step) {
    state = dapi_step(params, state, DapiInputs{0.0, c + state.e_v, r_i, {}, neighbours}, kH);
  }
  const double exact = e_eq + (1.0 - e_eq) * std::exp(-params.xi / params.kappa_s * steps * kH);
  EXPECT_NEAR(state.e_v, exact, 1e-11);  // round-off over 300 steps of values ~1
}

TEST(ControlDiscretization, PhaseStepIntegratesHeldRateAndWrapsShortWay) {
  const PhaseConsensusParams params;  // d = 1/s
  // Neighbour at -179 deg, own PCC at +179 deg: the wrapped difference is
  // -2 deg (not 358 deg), so eq. (8) pushes delta *up*, across +-180.
  const double theta_i = degrees_to_radians(179.0);
  const std::vector<NeighbourTerm> n{{degrees_to_radians(-179.0), 1.0, Freshness::fresh}};
  const PhaseConsensusInputs in{0.0, theta_i, n};
  EXPECT_NEAR(phase_rate_rad_s(params, in), degrees_to_radians(2.0), 1e-12);
  const PhaseConsensusState next = phase_consensus_step(params, {std::numbers::pi}, in, kH);
  // pi + 2 deg * h wraps to -pi + 2 deg * h.
  EXPECT_NEAR(next.delta_rad, -std::numbers::pi + degrees_to_radians(2.0) * kH, 1e-12);
}

TEST(ControlDiscretization, WrapToPiRangeIsHalfOpen) {
  EXPECT_DOUBLE_EQ(wrap_to_pi(std::numbers::pi), std::numbers::pi);
  EXPECT_DOUBLE_EQ(wrap_to_pi(-std::numbers::pi), std::numbers::pi);
  EXPECT_NEAR(wrap_to_pi(3.0 * std::numbers::pi + 0.1), -std::numbers::pi + 0.1, 1e-12);
  EXPECT_NEAR(phase_difference(0.1, 2.0 * std::numbers::pi - 0.1), 0.2, 1e-12);
}

TEST(ControlDiscretization, DwellCountsUninterruptedTimeInIntegerNanoseconds) {
  constexpr Nanoseconds tick = 11'100'000;
  constexpr Nanoseconds dwell = kNsPerSecond;
  DwellState s;
  int ticks_true = 0;
  // 1 s / 11.1 ms = 90.09: the flag rises at the 92nd true sample (held 91 ticks).
  while (!dwell_satisfied(s, dwell)) {
    s = dwell_step(s, true, tick);
    ++ticks_true;
    ASSERT_LT(ticks_true, 200);
  }
  EXPECT_EQ(ticks_true, 92);
  s = dwell_step(s, false, tick);
  EXPECT_FALSE(dwell_satisfied(s, dwell));
  s = dwell_step(s, true, tick);
  EXPECT_FALSE(dwell_satisfied(s, dwell));  // restarted from zero
  EXPECT_TRUE(dwell_satisfied(s, 0));       // no dwell: passes at once
}

}  // namespace
}  // namespace nmg::control
