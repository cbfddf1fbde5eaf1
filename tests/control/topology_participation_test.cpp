// Electrical clusters from breaker states, the consensus gains they switch,
// participation factors and the setpoint hand-over at connection.
#include <vector>

#include <gtest/gtest.h>

#include <numbers>

#include "nmg/control/ibr_controller.h"
#include "nmg/control/participation.h"
#include "nmg/control/topology_gains.h"

namespace nmg::control {
namespace {

// The brief's 7-MG tree: 1-2, 1-4, 2-3, 4-5, 5-6, 5-7 (breakers 0..5).
ClusterMap brief_tree() {
  return ClusterMap(7, {{1, 2}, {1, 4}, {2, 3}, {4, 5}, {5, 6}, {5, 7}});
}

std::uint64_t closed(std::initializer_list<int> breakers) {
  std::uint64_t mask = 0;
  for (int b : breakers) mask |= std::uint64_t{1} << b;
  return mask;
}

TEST(ControlClusterMap, ClustersFollowClosedBreakersOnly) {
  ClusterMap map = brief_tree();
  for (MgId a = 1; a <= 7; ++a) {
    for (MgId b = 1; b <= 7; ++b) EXPECT_EQ(map.connected(a, b), a == b);
  }
  // Close 2-3 and 5-6 and 5-7: clusters {1}, {2,3}, {4}, {5,6,7}.
  map.update(closed({2, 4, 5}));
  EXPECT_TRUE(map.connected(2, 3));
  EXPECT_TRUE(map.connected(6, 7));  // two hops through MG5
  EXPECT_FALSE(map.connected(1, 2));
  EXPECT_FALSE(map.connected(4, 5));
  EXPECT_EQ(map.cluster_label(7), 5);  // the smallest id of {5,6,7}
  // All closed: one island.
  map.update(closed({0, 1, 2, 3, 4, 5}));
  for (MgId a = 1; a <= 7; ++a) EXPECT_EQ(map.cluster_label(a), 1);
  // Opening one breaker again splits it.
  map.update(closed({0, 1, 2, 4, 5}));
  EXPECT_FALSE(map.connected(1, 5));
  EXPECT_TRUE(map.connected(3, 4));
}

TEST(ControlTopologyGains, DapiBetweenConnectedPhaseBetweenApartNothingDuringSoftStart) {
  const ConsensusGains connected = consensus_gains(true, true, false);
  EXPECT_EQ(connected.a, 1.0);
  EXPECT_EQ(connected.b, 1.0);
  EXPECT_EQ(connected.d, 0.0);
  const ConsensusGains apart = consensus_gains(true, false, false);
  EXPECT_EQ(apart.a, 0.0);
  EXPECT_EQ(apart.b, 0.0);
  EXPECT_EQ(apart.d, 1.0);
  for (bool conn : {false, true}) {
    const ConsensusGains no_link = consensus_gains(false, conn, false);
    const ConsensusGains ramp = consensus_gains(true, conn, true);
    EXPECT_EQ(no_link.a + no_link.b + no_link.d, 0.0);
    EXPECT_EQ(ramp.a + ramp.b + ramp.d, 0.0);
  }
}

// Ratings 1, 1, 2 MVA; islanded setpoints (the MGs' own loads) from the brief's table.
const IslandedSetpoint kMg[3] = {{400e3, 200e3, 1e6}, {360e3, 180e3, 1e6}, {755e3, 470e3, 2e6}};

TEST(ControlParticipation, SharesAreRatingFractionsOfTheClusterTotal) {
  ClusterMap map(3, {{1, 2}, {2, 3}});
  SetpointLedger ledger(3);
  for (MgId id = 1; id <= 3; ++id) ledger.record(id, kMg[id - 1]);

  // Islanded: each keeps its own setpoint, alpha = 1.
  for (MgId id = 1; id <= 3; ++id) {
    const ClusterShare s = cluster_share(id, kMg[id - 1], map, ledger);
    EXPECT_DOUBLE_EQ(s.alpha, 1.0);
    EXPECT_DOUBLE_EQ(s.p_star_w, kMg[id - 1].p_star_w);
    EXPECT_DOUBLE_EQ(s.q_star_var, kMg[id - 1].q_star_var);
  }
  // All connected: alpha = S_i / 4 MVA, P* = alpha * 1515 kW, Q* = alpha * 850 kvar.
  map.update(0b11);
  const double alpha[3] = {0.25, 0.25, 0.5};
  double p_sum = 0.0, q_sum = 0.0;
  for (MgId id = 1; id <= 3; ++id) {
    const ClusterShare s = cluster_share(id, kMg[id - 1], map, ledger);
    EXPECT_TRUE(s.complete);
    EXPECT_EQ(s.cluster_size, 3u);
    EXPECT_DOUBLE_EQ(s.alpha, alpha[id - 1]);
    EXPECT_NEAR(s.p_star_w, alpha[id - 1] * 1515e3, 1e-6);
    EXPECT_NEAR(s.q_star_var, alpha[id - 1] * 850e3, 1e-6);
    p_sum += s.p_star_w;
    q_sum += s.q_star_var;
  }
  // The hand-over conserves the cluster's total setpoints.
  EXPECT_NEAR(p_sum, 1515e3, 1e-6);
  EXPECT_NEAR(q_sum, 850e3, 1e-6);
}

TEST(ControlParticipation, IncompleteLedgerKeepsIslandedSetpoints) {
  ClusterMap map(3, {{1, 2}, {2, 3}});
  map.update(0b11);
  SetpointLedger ledger(3);  // MG1 knows MG2 (its neighbour) but not MG3, two hops away
  ledger.record(2, kMg[1]);
  const ClusterShare s = cluster_share(1, kMg[0], map, ledger);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.cluster_size, 3u);
  EXPECT_DOUBLE_EQ(s.p_star_w, kMg[0].p_star_w);
  EXPECT_DOUBLE_EQ(s.q_star_var, kMg[0].q_star_var);
  ledger.record(3, kMg[2]);  // e.g. preloaded from the scenario (tertiary level)
  EXPECT_TRUE(cluster_share(1, kMg[0], map, ledger).complete);
}

// Through the controller: the P* in the droop switches at the first tick the
// cluster includes the neighbour, learned from its consensus sample.
TEST(ControlParticipation, ControllerHandsOverSetpointsAtConnection) {
  ClusterMap map(2, {{1, 2}});
  IbrControllerParams params;
  params.id = 1;
  params.islanded = kMg[0];
  params.soft_start.ramp_ns = 0;
  IbrController controller(params, 2);
  NeighbourConsensus neighbour{2, SampleAge{true, false, 0}, {}};
  neighbour.last = {.ibr_id = 2, .p_star_islanded_w = kMg[2].p_star_w, .q_star_islanded_var = kMg[2].q_star_var,
                   .s_rated_va = kMg[2].s_rated_va};
  const IbrControllerInputs in{kNsPerSecond, {}, {&neighbour, 1}, {}, {}};

  IbrControllerOutputs out = controller.step(in, map);
  EXPECT_DOUBLE_EQ(out.share.p_star_w, kMg[0].p_star_w);
  map.update(0b1);
  const DapiState before = controller.state().dapi;
  out = controller.step(in, map);
  // alpha_1 = 1 / 3; P_1* = (400 + 755) / 3 kW, Q_1* = (200 + 470) / 3 kvar.
  EXPECT_NEAR(out.share.alpha, 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(out.share.p_star_w, 1155e3 / 3.0, 1e-6);
  EXPECT_NEAR(out.share.q_star_var, 670e3 / 3.0, 1e-6);
  // The droop uses it: with P = Q = 0 measured, eqs. (4)-(5) give
  // omega - omega* = m P* + Omega, V - V* = n Q* + e.
  EXPECT_NEAR(out.droop.omega_error_rad_s,
              paper::kDroopMRadSPerW * 1155e3 / 3.0 + before.omega_secondary_rad_s, 1e-12);
  EXPECT_NEAR(out.droop.v_error_v, paper::kDroopNVPerVar * 670e3 / 3.0 + before.e_v, 1e-12);
}

}  // namespace
}  // namespace nmg::control

namespace nmg::control {
namespace {

// A controller back mid-run (restarted or resumed) starts bumpless: its first
// references are the operating point it measures, whatever it held before.
TEST(ControlRejoin, ResumedControllerCommandsExactlyTheMeasuredOperatingPoint) {
  ClusterMap map(2, {{1, 2}});
  IbrControllerParams params;
  params.id = 1;
  params.islanded = kMg[0];
  IbrController controller(params, 2, IbrControllerState{{0.3, -7.0}, {1.0}, {}});  // stale, far-off states
  // 5 s into the run, islanded, carrying 20 kW more than P* at 59.98 Hz and 1 % below V*.
  const MeasurementData m{.p_w = kMg[0].p_star_w + 2.0e4,
                          .q_var = kMg[0].q_star_var - 1.0e4,
                          .v_peak_v = 0.99 * paper::kVStarPeakV,
                          .omega_rad_s = 2.0 * std::numbers::pi * 59.98,
                          .theta_rad = 0.05};
  const IbrControllerInputs in{5 * kNsPerSecond, m, {}, {}, {}};
  controller.resume_from(in, map);
  const IbrControllerOutputs out = controller.step(in, map);
  // Independent of the controller: the droop of eqs. (4)-(5) must give what is measured.
  EXPECT_NEAR(out.droop.omega_rad_s, m.omega_rad_s, 1e-9);
  EXPECT_NEAR(out.v_ref_v, m.v_peak_v, 1e-9);
  EXPECT_NEAR(out.delta_ref_rad, m.theta_rad, 1e-12);
  EXPECT_FALSE(out.sync_local);  // the dwell starts over: no sync flag at once
}

}  // namespace
}  // namespace nmg::control
