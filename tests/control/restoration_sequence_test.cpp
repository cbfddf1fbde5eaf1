// The Section IV sequence on a 3-MG reference NMG with the paper's and the
// brief's parameters: soft start islanded, sync checks, relay closures,
// hand-over and regulation after connection; and a lost agent.
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "nmg/control/angle.h"
#include "test_networks.h"

namespace nmg::control {
namespace {

using reference::NmgSnapshot;
using reference::ReferenceNmg;
using reference::ReferenceNmgSpec;

const std::vector<std::pair<MgId, MgId>> kChain{{1, 2}, {2, 3}};

ReferenceNmgSpec paper_sequence() {
  ReferenceNmgSpec spec = testing::make_nmg(
      {{400e3, 200e3}, {360e3, 180e3}, {320e3, 160e3}}, kChain, kChain);
  spec.initial_delta_rad = {0.0, degrees_to_radians(20.0), degrees_to_radians(-15.0)};
  return spec;  // soft start 0.5 s, T_com = 1 s, dwell 1 s, relays on
}

struct Closure {
  double t_s = -1.0;
};

// Runs to t_end, recording when each breaker closes and checking at every
// closure that the relay saw both sides' IBR_SYNC = 1 (they are published one
// tick before the relay acts, which is one tick before the plant applies it).
std::vector<Closure> run_and_watch(ReferenceNmg& nmg, const ReferenceNmgSpec& spec, double t_end_s,
                                   bool& closed_without_sync) {
  std::vector<Closure> closures(spec.breakers.size());
  std::vector<NmgSnapshot> history;
  closed_without_sync = false;
  while (nmg.snapshot().time_ns < static_cast<Nanoseconds>(t_end_s * 1e9)) {
    nmg.step();
    history.push_back(nmg.snapshot());
    const std::size_t now = history.size() - 1;
    for (std::size_t b = 0; b < closures.size(); ++b) {
      const bool closed = (history[now].breakers_closed >> b & 1u) != 0;
      if (!closed || closures[b].t_s >= 0.0) continue;
      closures[b].t_s = to_seconds(history[now].time_ns);
      const NmgSnapshot& seen = history.at(now - 2);  // flags the relay decided on
      for (MgId side : {spec.breakers[b].side_a, spec.breakers[b].side_b}) {
        if (!seen.ibrs[side - 1u].outputs.sync) closed_without_sync = true;
      }
    }
  }
  return closures;
}

TEST(ControlRestoration, BreakersCloseOnlyAfterSoftStartDwellAndBothSidesSynced) {
  const ReferenceNmgSpec spec = paper_sequence();
  ReferenceNmg nmg(spec);
  bool closed_without_sync = true;
  const auto closures = run_and_watch(nmg, spec, 20.0, closed_without_sync);
  EXPECT_FALSE(closed_without_sync);
  for (std::size_t b = 0; b < closures.size(); ++b) {
    std::printf("breaker %zu closed at t = %.3f s\n", b, closures[b].t_s);
    // Not before the ramp (0.5 s) plus the dwell (1 s); by 10 s at the latest
    // (the paper: about 3 s with its own, unpublished, network).
    EXPECT_GE(closures[b].t_s, 1.5);
    EXPECT_LE(closures[b].t_s, 10.0);
  }
}

TEST(ControlRestoration, AfterConnectionFrequencyRestoredAndPowerSharedByRating) {
  const ReferenceNmgSpec spec = paper_sequence();
  ReferenceNmg nmg(spec);
  nmg.run_until(40 * kNsPerSecond);
  const auto& ibrs = nmg.snapshot().ibrs;
  ASSERT_EQ(nmg.snapshot().breakers_closed, 0b11u);
  const double total_load_kw = 400 + 360 + 320;
  for (const auto& ibr : ibrs) {
    // Inside the sync band by far; with tau ~ 2.4 s, 30 s after closing.
    EXPECT_LT(std::abs(ibr.measured.omega_rad_s - paper::kOmegaStarRadS), 1e-4);
    // Equal ratings: alpha = 1/3 of the islanded total, and P within 1 % of
    // it (the load at the operating voltage differs slightly from nominal).
    EXPECT_NEAR(ibr.outputs.share.alpha, 1.0 / 3.0, 1e-12);
    EXPECT_NEAR(ibr.outputs.share.p_star_w, total_load_kw * 1e3 / 3.0, 1e-6);
    EXPECT_NEAR(ibr.measured.p_w, total_load_kw * 1e3 / 3.0, 0.01 * total_load_kw * 1e3 / 3.0);
    // Section IV: voltage within +-5 % of V*.
    EXPECT_LT(std::abs(ibr.measured.v_peak_v / paper::kVStarPeakV - 1.0), 0.05);
  }
}

TEST(ControlRestoration, LostAgentKeepsItsBreakerOpenOthersStillClose) {
  const ReferenceNmgSpec spec = paper_sequence();
  ReferenceNmg nmg(spec);
  nmg.run_until(kNsPerSecond);  // still in the dwell: nothing closed yet
  ASSERT_EQ(nmg.snapshot().breakers_closed, 0u);
  nmg.lose_agent(3);
  nmg.run_until(20 * kNsPerSecond);
  // Breaker 0 (MG1-MG2) closes: MG2 drops the lost MG3 from its checks.
  // Breaker 1 (MG2-MG3) never does: its relay has no fresh flag from MG3.
  EXPECT_EQ(nmg.snapshot().breakers_closed, 0b01u);
}

}  // namespace
}  // namespace nmg::control
