// The Fig. 2 phase term compares this IBR's PCC angle with each neighbour's,
// which arrives every T_com = 1 s and may be up to consensus_max_age old. A
// neighbour slipping at 0.01 Hz drifts 3.6 deg per second against the
// nominal frame, so an old angle taken at face value can hide a phase error
// far past Table I's 2.5 deg. The controller brings it to the current tick
// with the neighbour's own frequency (angle.h, angle_now).
#include <gtest/gtest.h>

#include <numbers>

#include "nmg/control/angle.h"
#include "nmg/control/ibr_controller.h"

namespace nmg::control {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// IBR 1 islanded from IBR 2 (breaker open, so d_12 = 1), both at V*, IBR 1
// exactly at f* with theta = 0, and the dwell off so one tick decides.
struct TwoIslands {
  ClusterMap map{2, {{1, 2}}};
  IbrControllerParams params;
  IbrController controller;
  TwoIslands() : params(make_params()), controller(params, 2) {}
  static IbrControllerParams make_params() {
    IbrControllerParams p;
    p.id = 1;
    p.soft_start.ramp_ns = 0;
    p.sync_local.dwell_ns = 0;
    return p;
  }

  // Neighbour 2's consensus sample: theta_j = 0 when sent, age_ns ago, at
  // f* + slip_hz; with `adjacent`, also its per-tick sync sample.
  SyncCheckLocalResult check(double slip_hz, Nanoseconds age_ns, std::span<const AdjacentSync> adjacent = {}) {
    NeighbourConsensus n{2, SampleAge{true, false, age_ns}, {}};
    n.last = {.ibr_id = 2, .theta_rad = 0.0, .omega_rad_s = paper::kOmegaStarRadS + kTwoPi * slip_hz};
    const MeasurementData own{.v_peak_v = paper::kVStarPeakV, .omega_rad_s = paper::kOmegaStarRadS};
    return controller.step(IbrControllerInputs{10 * kNsPerSecond, own, {&n, 1}, adjacent, {}}, map).local_check;
  }
};

TEST(ControlNeighbourAngle, AnOldAngleOfASlippingNeighbourIsBroughtToNow) {
  // Analytic: 0.009 Hz for 2.4 s is 0.0216 turns, 7.776 deg.
  TwoIslands t;
  const SyncCheckLocalResult r = t.check(0.009, 2400 * kNsPerMilli);
  EXPECT_NEAR(r.phase_sum_rad * 180.0 / std::numbers::pi, 360.0 * 0.009 * 2.4, 1e-9);
  EXPECT_FALSE(r.conditions_met);  // a 2.4 s old theta at face value (0 deg) would pass
}

TEST(ControlNeighbourAngle, TheSameOldAngleWithoutSlipStillPasses) {
  // The negative control: only the slip differs, so the refusal above is the slip's.
  TwoIslands t;
  const SyncCheckLocalResult r = t.check(0.0, 2400 * kNsPerMilli);
  EXPECT_NEAR(r.phase_sum_rad, 0.0, 1e-12);
  EXPECT_TRUE(r.conditions_met);
}

TEST(ControlNeighbourAngle, AFreshAngleOfASlippingNeighbourPasses) {
  // 0.009 Hz for one control tick (11.1 ms) is 0.036 deg: far inside 2.5 deg.
  TwoIslands t;
  const SyncCheckLocalResult r = t.check(0.009, 11'100'000);
  EXPECT_NEAR(r.phase_sum_rad * 180.0 / std::numbers::pi, 360.0 * 0.009 * 0.0111, 1e-9);
  EXPECT_TRUE(r.conditions_met);
}

TEST(ControlNeighbourAngle, AnAdjacentMicrogridsPerTickAngleWinsOverItsConsensusSample) {
  // The consensus sample (2.4 s old, no slip) says 0 deg; the sync sample of
  // the same IBR, one tick old, says 4 deg: the current angle is the latter.
  TwoIslands t;
  const AdjacentSync adjacent{
      2, SampleAge{true, false, 11'100'000},
      {.ibr_id = 2, .sync_local = true, .theta_rad = 4.0 * std::numbers::pi / 180.0, .omega_rad_s = paper::kOmegaStarRadS}};
  const SyncCheckLocalResult r = t.check(0.0, 2400 * kNsPerMilli, {&adjacent, 1});
  EXPECT_NEAR(r.phase_sum_rad * 180.0 / std::numbers::pi, 4.0, 1e-9);
  EXPECT_FALSE(r.conditions_met);
  // A stale sync sample (1 s old, past sync_flag_max_age) is not used.
  AdjacentSync stale = adjacent;
  stale.age.age_ns = kNsPerSecond;
  EXPECT_NEAR(t.check(0.0, 2400 * kNsPerMilli, {&stale, 1}).phase_sum_rad, 0.0, 1e-12);
}

TEST(ControlNeighbourAngle, BroughtToNowWrapsTheShortWayRound) {
  // 170 deg advanced by 1 Hz slip for 0.05 s (18 deg) is 188 deg = -172 deg.
  const double theta = angle_now(170.0 * std::numbers::pi / 180.0, paper::kOmegaStarRadS + kTwoPi * 1.0,
                                 paper::kOmegaStarRadS, 0.05);
  EXPECT_NEAR(theta * 180.0 / std::numbers::pi, -172.0, 1e-9);
}

}  // namespace
}  // namespace nmg::control
