// Truth tables of the local sync check (Fig. 2), the second stage (Fig. 3),
// the SR latch (Fig. 4) and the relay that feeds it, with dwell, stale data
// and lost neighbours.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "nmg/control/breaker_latch_fig4.h"
#include "nmg/control/neighbour_data.h"
#include "nmg/control/relay_logic.h"
#include "nmg/control/sync_check_local_fig2.h"
#include "nmg/control/sync_check_stage2_fig3.h"

namespace nmg::control {
namespace {

constexpr Nanoseconds kTick = paper::kControlPeriodNs;
constexpr double kTwoPi = 2.0 * std::numbers::pi;

TEST(ControlFreshness, ClassifiesByLivelinessReceiptAndAge) {
  constexpr Nanoseconds max_age = 2 * kNsPerSecond;
  EXPECT_EQ(classify_sample({true, false, max_age}, max_age), Freshness::fresh);  // inclusive
  EXPECT_EQ(classify_sample({true, false, max_age + 1}, max_age), Freshness::stale);
  EXPECT_EQ(classify_sample({true, false, -1}, max_age), Freshness::stale);  // from the future
  EXPECT_EQ(classify_sample({false, false, 0}, max_age), Freshness::missing);
  EXPECT_EQ(classify_sample({true, true, 0}, max_age), Freshness::lost);  // lost wins
}

// Inputs that pass every Table I condition, from which each case departs in one.
struct LocalCase {
  double df_hz = 0.0;
  double dv_fraction = 0.0;
  std::vector<NeighbourTerm> thetas{{0.0, 1.0, Freshness::fresh}};
  double theta_i = 0.0;
  bool soft_start_done = true;
  double trim_fraction = 0.0;  // tie voltage trim of V*
};

bool conditions_met(const LocalCase& c) {
  const SyncCheckLocalParams params;
  const SyncCheckLocalInputs in{paper::kOmegaStarRadS + kTwoPi * c.df_hz, paper::kOmegaStarRadS,
                                paper::kVStarPeakV * (1.0 + c.dv_fraction), paper::kVStarPeakV,
                                paper::kVStarPeakV * c.trim_fraction, c.theta_i, c.thetas, c.soft_start_done,
                                kTick};
  return sync_check_local(params, DwellState{}, in).conditions_met;
}

TEST(ControlSyncCheckLocal, EachTableOneConditionIsNecessary) {
  EXPECT_TRUE(conditions_met({}));
  // Frequency: |df| < 0.01 Hz, either sign.
  EXPECT_TRUE(conditions_met({.df_hz = 0.0099}));
  EXPECT_FALSE(conditions_met({.df_hz = 0.0101}));
  EXPECT_FALSE(conditions_met({.df_hz = -0.0101}));
  // Voltage: |dV| < 1 % of V*.
  EXPECT_TRUE(conditions_met({.dv_fraction = -0.0099}));
  EXPECT_FALSE(conditions_met({.dv_fraction = 0.0101}));
  EXPECT_FALSE(conditions_met({.dv_fraction = -0.0101}));
  // Phase: the *sum* over neighbours of |theta_i - theta_j| < 2.5 deg, so two
  // neighbours 1.5 deg away each fail although each alone would pass.
  const double deg = degrees_to_radians(1.0);
  EXPECT_TRUE(conditions_met({.thetas = {{1.5 * deg, 1.0, Freshness::fresh}}}));
  EXPECT_FALSE(conditions_met({.thetas = {{1.5 * deg, 1.0, Freshness::fresh},
                                          {-1.5 * deg, 1.0, Freshness::fresh}}}));
  // Wrapped: 359 deg and -0.5 deg are 0.5 deg and 1.5 deg apart from 0.
  EXPECT_TRUE(conditions_met({.thetas = {{359.0 * deg, 1.0, Freshness::fresh},
                                         {-0.5 * deg, 1.0, Freshness::fresh}}}));
  // A neighbour already electrically connected (d_ij = 0) is not in the sum.
  EXPECT_TRUE(conditions_met({.thetas = {{30.0 * deg, 0.0, Freshness::fresh}}}));
  // No check passes during the soft start.
  EXPECT_FALSE(conditions_met({.soft_start_done = false}));
}

TEST(ControlSyncCheckLocal, ATieVoltageTrimStretchesTheVoltageBandToTheMatchedVStar) {
  // Trim +2.5 %: on target from V* to V* + 2.5 %, so within 1 % of that stretch passes.
  EXPECT_TRUE(conditions_met({.dv_fraction = 0.025, .trim_fraction = 0.025}));   // at the matched V*
  EXPECT_TRUE(conditions_met({.dv_fraction = 0.0, .trim_fraction = 0.025}));     // held at V* (in a cluster)
  EXPECT_TRUE(conditions_met({.dv_fraction = 0.0349, .trim_fraction = 0.025}));
  EXPECT_FALSE(conditions_met({.dv_fraction = 0.0351, .trim_fraction = 0.025}));
  EXPECT_FALSE(conditions_met({.dv_fraction = -0.0101, .trim_fraction = 0.025}));  // below V*: no stretch
  // A negative trim stretches downwards only.
  EXPECT_TRUE(conditions_met({.dv_fraction = -0.0349, .trim_fraction = -0.025}));
  EXPECT_FALSE(conditions_met({.dv_fraction = 0.0101, .trim_fraction = -0.025}));
}

TEST(ControlSyncCheckLocal, StaleOrMissingPhaseDataFailsLostNeighbourIsDropped) {
  const NeighbourTerm good{0.0, 1.0, Freshness::fresh};
  EXPECT_FALSE(conditions_met({.thetas = {good, {0.0, 1.0, Freshness::stale}}}));
  EXPECT_FALSE(conditions_met({.thetas = {good, {0.0, 1.0, Freshness::missing}}}));
  // A lost neighbour's last angle (here 90 deg off) does not count.
  EXPECT_TRUE(conditions_met({.thetas = {good, {std::numbers::pi / 2, 1.0, Freshness::lost}}}));
  // Without any usable neighbour the phase term is empty: nothing to agree with.
  EXPECT_TRUE(conditions_met({.thetas = {}}));
}

TEST(ControlSyncCheckLocal, FlagRisesOnlyAfterConditionsHeldForDwell) {
  const SyncCheckLocalParams params;  // 1 s dwell
  const std::vector<NeighbourTerm> thetas{{0.0, 1.0, Freshness::fresh}};
  SyncCheckLocalInputs in{paper::kOmegaStarRadS, paper::kOmegaStarRadS, paper::kVStarPeakV,
                          paper::kVStarPeakV, 0.0, 0.0, thetas, true, kTick};
  DwellState dwell;
  Nanoseconds held = 0;
  int ticks = 0;
  // The flag is false while held < 1 s and true from the first tick at which
  // held >= 1 s: held = (ticks - 1) * 11.1 ms.
  for (; ticks < 200; ++ticks) {
    const SyncCheckLocalResult r = sync_check_local(params, dwell, in);
    dwell = r.dwell;
    held = ticks * kTick;
    ASSERT_TRUE(r.conditions_met);
    if (r.sync_local) break;
  }
  EXPECT_GE(held, params.dwell_ns);
  EXPECT_LT(held - kTick, params.dwell_ns);
  // One tick out of tolerance resets the dwell: the flag drops at once.
  in.omega_measured_rad_s += kTwoPi * 0.02;
  SyncCheckLocalResult r = sync_check_local(params, dwell, in);
  EXPECT_FALSE(r.sync_local);
  in.omega_measured_rad_s = paper::kOmegaStarRadS;
  r = sync_check_local(params, r.dwell, in);
  EXPECT_TRUE(r.conditions_met);
  EXPECT_FALSE(r.sync_local);
}

TEST(ControlSyncCheckStage2, RequiresOwnAndEveryAdjacentFreshLocalCheck) {
  const PeerFlag yes{true, Freshness::fresh};
  const PeerFlag no{false, Freshness::fresh};
  auto stage2 = [](bool own, std::vector<PeerFlag> adjacent) {
    return sync_check_stage2({own, adjacent});
  };
  EXPECT_TRUE(stage2(true, {yes, yes}));
  EXPECT_TRUE(stage2(true, {}));  // an MG with no adjacent MG
  EXPECT_FALSE(stage2(false, {yes, yes}));
  EXPECT_FALSE(stage2(true, {yes, no}));
  EXPECT_FALSE(stage2(true, {yes, {true, Freshness::stale}}));
  EXPECT_FALSE(stage2(true, {yes, {true, Freshness::missing}}));
  EXPECT_TRUE(stage2(true, {yes, {false, Freshness::lost}}));  // dropped, see header
  EXPECT_FALSE(stage2(false, {{true, Freshness::lost}}));
}

TEST(ControlBreakerLatch, SrTruthTableResetDominatesAndRearmsOnLowSet) {
  const BreakerLatchState open_armed{false, true};
  // S=0 R=0 holds; S=1 sets; R=1 resets whatever S.
  EXPECT_EQ(breaker_latch_step(open_armed, {false, false}).close, false);
  EXPECT_EQ(breaker_latch_step(open_armed, {true, false}).close, true);
  EXPECT_EQ(breaker_latch_step({true, true}, {false, false}).close, true);
  EXPECT_EQ(breaker_latch_step({true, true}, {true, true}).close, false);
  EXPECT_EQ(breaker_latch_step(open_armed, {true, true}).close, false);
  // After a reset with set still high, it does not reclose until set drops.
  BreakerLatchState s = breaker_latch_step({true, true}, {true, true});
  s = breaker_latch_step(s, {true, false});
  EXPECT_FALSE(s.close);
  s = breaker_latch_step(s, {false, false});
  EXPECT_FALSE(s.close);
  s = breaker_latch_step(s, {true, false});
  EXPECT_TRUE(s.close);
}

class ControlRelayLogic : public ::testing::Test {
 protected:
  RelayLogicOutputs step(RelaySideSync a, RelaySideSync b, bool open = false) {
    const RelaySideSync sides[2] = {a, b};
    const RelayLogicOutputs out = relay_logic_step(params_, latch_, {sides, open});
    latch_ = out.latch;
    return out;
  }
  static RelaySideSync side(bool sync, Nanoseconds age_ns = kTick, bool received = true,
                            bool lost = false) {
    return {1, sync, SampleAge{received, lost, age_ns}};
  }
  RelayLogicParams params_;
  BreakerLatchState latch_;
};

TEST_F(ControlRelayLogic, BreakerNeverClosesBeforeBothSidesSynced) {
  EXPECT_FALSE(step(side(true), side(false)).close_command);
  EXPECT_FALSE(step(side(false), side(true)).close_command);
  EXPECT_FALSE(step(side(false), side(false)).close_command);
  EXPECT_TRUE(step(side(true), side(true)).close_command);
}

TEST_F(ControlRelayLogic, NeverClosesOnStaleMissingOrLostData) {
  const Nanoseconds old = params_.sync_max_age_ns + 1;
  EXPECT_FALSE(step(side(true), side(true, old)).close_command);
  EXPECT_FALSE(step(side(true), side(true, kTick, false)).close_command);
  EXPECT_FALSE(step(side(true), side(true, kTick, true, true)).close_command);
  EXPECT_FALSE(step(side(true, params_.sync_max_age_ns), side(true, old)).close_command);
  EXPECT_TRUE(step(side(true, params_.sync_max_age_ns), side(true)).close_command);
}

TEST_F(ControlRelayLogic, StaysClosedWhenFlagsDropOrGoStaleOpensOnlyOnCommand) {
  ASSERT_TRUE(step(side(true), side(true)).close_command);
  EXPECT_TRUE(step(side(false), side(false)).close_command);  // post-closure transient
  EXPECT_TRUE(step(side(true, 10 * kNsPerSecond), side(true, 0, false)).close_command);  // comms lost
  EXPECT_FALSE(step(side(true), side(true), true).close_command);  // explicit open
  EXPECT_FALSE(step(side(true), side(true)).close_command);  // no reclose until re-armed
  EXPECT_FALSE(step(side(false), side(true)).close_command);
  EXPECT_TRUE(step(side(true), side(true)).close_command);
}

}  // namespace
}  // namespace nmg::control
