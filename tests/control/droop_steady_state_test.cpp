// Primary droop (eqs. 1-3) on the reference network against the analytic
// operating point: two inverters behind reactances X1, X2 feeding one load bus.
#include <cmath>
#include <cstdio>
#include <complex>

#include <gtest/gtest.h>

#include "nmg/control/reference/reference_nmg.h"

namespace nmg::control {
namespace {

using reference::ReferenceNmg;
using reference::ReferenceNmgSpec;

constexpr double kX1 = 0.01, kX2 = 0.02;  // ohm, lossless branches
constexpr double kLoadP = 500e3, kLoadQ = 100e3;
constexpr double kM1 = 1e-6, kM2 = 2e-6;  // rad/s/W: inverter 2 droops twice as much
constexpr double kPStar1 = 300e3, kPStar2 = 100e3;

// The operating point in closed form, for a given angle difference d = delta1 - delta2
// of the stiff sources E1 = V* e^{jd}, E2 = V*: nodal voltage of the load bus
// V_L = (y1 E1 + y2 E2) / (y1 + y2 + Y_load), P_k = 1.5 Re(E_k conj(y_k (E_k - V_L))).
struct TwoSourceFlow {
  double p1, p2;
};
TwoSourceFlow flows_at(double d) {
  const double v = paper::kVStarPeakV;
  const std::complex<double> y1 = 1.0 / std::complex<double>(0, kX1);
  const std::complex<double> y2 = 1.0 / std::complex<double>(0, kX2);
  const std::complex<double> y_load = std::complex<double>(kLoadP, -kLoadQ) / (1.5 * v * v);
  const std::complex<double> e1 = std::polar(v, d), e2 = v;
  const std::complex<double> vl = (y1 * e1 + y2 * e2) / (y1 + y2 + y_load);
  return {1.5 * std::real(e1 * std::conj(y1 * (e1 - vl))),
          1.5 * std::real(e2 * std::conj(y2 * (e2 - vl)))};
}

// Steady state: both sources turn at one frequency, so
// m1 (P1 - P1*) = m2 (P2 - P2*); solved for d by bisection.
double steady_state_angle() {
  auto mismatch = [](double d) {
    const TwoSourceFlow f = flows_at(d);
    return kM1 * (f.p1 - kPStar1) - kM2 * (f.p2 - kPStar2);
  };
  double lo = -0.5, hi = 0.5;  // rad; mismatch changes sign in between
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mismatch(lo) * mismatch(mid) <= 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

ReferenceNmgSpec two_inverters_one_load() {
  ReferenceNmgSpec spec;
  spec.network.bus_count = 1;
  spec.network.v_nominal_v = paper::kVStarPeakV;
  spec.network.inverters = {{0, {0.0, kX1}}, {0, {0.0, kX2}}};
  spec.network.loads = {{0, kLoadP, kLoadQ}};
  const double m[2] = {kM1, kM2};
  const double p_star[2] = {kPStar1, kPStar2};
  for (MgId id = 1; id <= 2; ++id) {
    IbrControllerParams p;
    p.id = id;
    p.islanded = {p_star[id - 1], 0.0, 1e6};
    p.droop.m_rad_s_per_w = m[id - 1];
    // n = 0 keeps the sources at V*: the P-f operating point is then one
    // scalar equation. eta = xi = 0 and no communication: no secondary action.
    p.droop.n_v_per_var = 0.0;
    p.dapi.eta = 0.0;
    p.dapi.xi = 0.0;
    p.soft_start.ramp_ns = 0;
    spec.ibrs.push_back(p);
  }
  spec.relays_enabled = false;
  return spec;
}

TEST(ControlDroop, SteadyStateMatchesAnalyticOperatingPoint) {
  ReferenceNmg nmg(two_inverters_one_load());
  nmg.run_until(10 * kNsPerSecond);

  const double d = steady_state_angle();
  const TwoSourceFlow expected = flows_at(d);
  const double omega_error = -kM1 * (expected.p1 - kPStar1);
  const auto& ibrs = nmg.snapshot().ibrs;
  std::printf("analytic: P1 = %.1f W, P2 = %.1f W, omega - omega* = %.6f rad/s; "
              "simulated: %.1f W, %.1f W, %.6f rad/s\n",
              expected.p1, expected.p2, omega_error, ibrs[0].measured.p_w, ibrs[1].measured.p_w,
              ibrs[0].outputs.droop.omega_error_rad_s);
  // The loop (filter 31.4 rad/s, droop gain ~25/s) has settled to round-off
  // after 10 s; 1 W on 500 kW and 1e-9 rad/s leave room for that only.
  EXPECT_NEAR(ibrs[0].measured.p_w, expected.p1, 1.0);
  EXPECT_NEAR(ibrs[1].measured.p_w, expected.p2, 1.0);
  for (const auto& ibr : ibrs) {
    EXPECT_NEAR(ibr.outputs.droop.omega_error_rad_s, omega_error, 1e-9);
    // The PCC turns at the droop frequency: the measured frequency agrees.
    EXPECT_NEAR(ibr.measured.omega_rad_s - paper::kOmegaStarRadS, omega_error, 1e-6);
  }
  // Lossless branches: the sources supply exactly the load at its voltage.
  // With m2 = 2 m1 the deviations split 2:1, P1 - P1* = 2 (P2 - P2*).
  EXPECT_NEAR(expected.p1 - kPStar1, 2.0 * (expected.p2 - kPStar2), 1e-3);
  EXPECT_LT(omega_error, 0.0);  // the load exceeds the setpoints: frequency sags
}

}  // namespace
}  // namespace nmg::control
