// Phase consensus (eq. 8) among islanded MGs: it converges on a connected
// communication graph at the rate of its algebraic connectivity, does not
// join the components of a disconnected one, and wraps angles the short way.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "nmg/control/angle.h"
#include "test_networks.h"

namespace nmg::control {
namespace {

using reference::ReferenceNmg;
using reference::ReferenceNmgSpec;

const std::vector<testing::MgData> kMgs{{400e3, 200e3}, {360e3, 180e3}, {320e3, 160e3}};
const std::vector<std::pair<MgId, MgId>> kTies{{1, 2}, {2, 3}};

double deg(double d) { return degrees_to_radians(d); }

// Islanded MGs (breakers open, relays off) with initial phases apart.
// isolate_phase: m = 0 and T_com = one tick, so that eq. (8) is the pure
// consensus delta' = -d L theta, theta = delta minus a constant PCC lag.
ReferenceNmgSpec islanded(const std::vector<std::pair<MgId, MgId>>& comm,
                          std::vector<double> initial_delta, bool isolate_phase) {
  ReferenceNmgSpec spec = testing::make_nmg(kMgs, kTies, comm);
  spec.relays_enabled = false;
  spec.initial_delta_rad = std::move(initial_delta);
  for (IbrControllerParams& p : spec.ibrs) {
    p.soft_start.ramp_ns = 0;
    if (isolate_phase) p.droop.m_rad_s_per_w = 0.0;
  }
  if (isolate_phase) spec.consensus_period_ns = spec.ibrs.front().control_period_ns;
  return spec;
}

double pcc_angle(const ReferenceNmg& nmg, MgId id) {
  return nmg.snapshot().ibrs[id - 1u].measured.theta_rad;
}

double max_disagreement(const ReferenceNmg& nmg) {
  double worst = 0.0;
  for (MgId a = 1; a <= 3; ++a)
    for (MgId b = a + 1; b <= 3; ++b)
      worst = std::max(worst, std::abs(phase_difference(pcc_angle(nmg, a), pcc_angle(nmg, b))));
  return worst;
}

TEST(ControlPhaseConsensus, ConvergesOnConnectedGraphAtAlgebraicConnectivity) {
  const std::vector<std::pair<MgId, MgId>> path{{1, 2}, {2, 3}};
  ReferenceNmg nmg(islanded(path, {0.0, deg(40.0), deg(-30.0)}, true));
  // d L of the path 1-2-3 has eigenvalues 0, 1, 3 (d = 1/s): the disagreement
  // decays as e^{-lambda_2 t}, lambda_2 computed here from the Laplacian.
  const Eigen::VectorXd eig =
      Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(testing::laplacian(3, path)).eigenvalues();
  const double lambda_2 = eig(1);
  nmg.run_until(5 * kNsPerSecond);  // the lambda_3 = 3/s part has gone (e^-12 relative)
  const double at_5 = max_disagreement(nmg);
  nmg.run_until(10 * kNsPerSecond);
  const double at_10 = max_disagreement(nmg);
  const double measured = std::log(at_5 / at_10) / 5.0;
  std::printf("lambda_2 = %.4f /s, measured %.4f /s\n", lambda_2, measured);
  // Forward-Euler phase step and one-tick-old neighbour angles: O(lambda h)
  // = 1 % from the continuous rate; 3 % bounds it.
  EXPECT_NEAR(measured, lambda_2, 0.03 * lambda_2);
  nmg.run_until(30 * kNsPerSecond);
  EXPECT_LT(max_disagreement(nmg), deg(1e-6));
}

TEST(ControlPhaseConsensus, DoesNotJoinComponentsOfDisconnectedGraph) {
  // MG3 has no communication link: {1, 2} agree, MG3 keeps its own phase.
  ReferenceNmg nmg(islanded({{1, 2}}, {0.0, deg(40.0), deg(-30.0)}, true));
  nmg.step();
  // Within a component the sum of eq. (8) cancels, so the mean PCC angle of
  // {1, 2} is invariant and so is MG3's angle: their gap is conserved.
  const double gap_0 = phase_difference(pcc_angle(nmg, 3),
                                        0.5 * (pcc_angle(nmg, 1) + pcc_angle(nmg, 2)));
  nmg.run_until(30 * kNsPerSecond);
  EXPECT_LT(std::abs(phase_difference(pcc_angle(nmg, 1), pcc_angle(nmg, 2))), deg(1e-6));
  const double gap = phase_difference(pcc_angle(nmg, 3), 0.5 * (pcc_angle(nmg, 1) + pcc_angle(nmg, 2)));
  EXPECT_NEAR(gap, gap_0, deg(0.01));  // conserved up to the first tick's transient
  EXPECT_GT(std::abs(gap), deg(30.0));
}

TEST(ControlPhaseConsensus, AgreesAcrossPlusMinusPiTheShortWay) {
  // 170 and -170 deg are 20 deg apart through 180: they must meet near 180,
  // not travel 340 deg through 0.
  ReferenceNmg nmg(islanded({{1, 2}, {2, 3}}, {deg(170.0), deg(-170.0), deg(175.0)}, true));
  nmg.run_until(30 * kNsPerSecond);
  for (MgId id = 1; id <= 3; ++id) {
    EXPECT_LT(std::abs(phase_difference(pcc_angle(nmg, id), std::numbers::pi)), deg(15.0));
  }
  EXPECT_LT(max_disagreement(nmg), deg(1e-6));
}

TEST(ControlPhaseConsensus, ConvergesWithPaperParametersAndOneSecondHold) {
  // Paper values: droop m, DAPI on (decentralized), T_com = 1 s hold of the
  // neighbours' angles. Converges within the 2.5 deg sum of Table I.
  ReferenceNmg nmg(islanded({{1, 2}, {2, 3}}, {0.0, deg(40.0), deg(-30.0)}, false));
  nmg.run_until(20 * kNsPerSecond);
  EXPECT_LT(max_disagreement(nmg), deg(0.5));
}

}  // namespace
}  // namespace nmg::control
