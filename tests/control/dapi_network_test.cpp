// DAPI (eqs. 6-7) on a 3-MG reference network, all breakers closed:
// frequency restored to omega*, proportional active sharing, the voltage /
// reactive trade-off of eq. (7), and decay rates that match the eigenvalues
// of the closed loop linearized by hand (Jacobian derived below, independent
// of the code under test apart from the operating point it settles at).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <complex>
#include <memory>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "test_networks.h"

namespace nmg::control {
namespace {

using reference::ReferenceNmg;
using reference::ReferenceNmgSpec;
using testing::MgData;

constexpr std::size_t kN = 3;
constexpr double kFilterRadS = 31.4;
const std::vector<std::pair<MgId, MgId>> kChain{{1, 2}, {2, 3}};

// Brief's MG1-MG3 loads; ratings 1, 1, 2 MVA with droop gains scaled by
// 1 MVA / S_i (m_i P_i* equal), the condition for proportional sharing.
ReferenceNmgSpec connected_chain() {
  ReferenceNmgSpec spec = testing::make_nmg(
      {{400e3, 200e3, 1e6}, {360e3, 180e3, 1e6}, {755e3, 470e3, 2e6}}, kChain, kChain);
  for (IbrControllerParams& p : spec.ibrs) {
    const double scale = 1e6 / p.islanded.s_rated_va;
    p.droop.m_rad_s_per_w *= scale;
    p.droop.n_v_per_var *= scale;
    p.soft_start.ramp_ns = 0;
  }
  spec.breakers_initially_closed = 0b11;
  spec.relays_enabled = false;
  // T_com = one control period: neighbour values one tick old, so the loop
  // is the continuous one the Jacobian describes (the paper's 1 s hold would
  // add a sampled-data effect the continuous linearization does not model).
  spec.consensus_period_ns = spec.ibrs.front().control_period_ns;
  spec.measurement_filter_rad_s = kFilterRadS;
  return spec;
}

// State x = [delta, Omega, e, P_f, Q_f] (each N long) of the continuous loop:
//   delta'  = -m (P_f - P*) + Omega                       (eq. 8, d = 0 when connected)
//   k Omega' = -eta (-m (P_f - P*) + Omega) - a L Omega     (eq. 6)
//   kappa e' = -xi (-n (Q_f - Q*) + e) - b L (Q_f / Q^r)    (eq. 7)
//   P_f' = w_c (P(delta, V) - P_f), Q_f' likewise, V = V* - n (Q_f - Q*) + e
// with S_i = 1.5 E_i conj(sum_j Y_ij E_j), E_j = V_j e^{j delta_j}:
//   dS_i/d delta_j = j [i=j] S_i - j 1.5 E_i conj(Y_ij E_j)
//   dS_i/dV_j      = [i=j] S_i / V_i + 1.5 E_i conj(Y_ij E_j) / V_j
struct Operating {
  Eigen::VectorXd delta, v;
};

Eigen::MatrixXd closed_loop_jacobian(const ReferenceNmgSpec& spec, const Eigen::MatrixXcd& y,
                                     const Operating& op) {
  const auto n = static_cast<Eigen::Index>(kN);
  const Eigen::MatrixXd lap = testing::laplacian(kN, kChain);
  Eigen::MatrixXd j = Eigen::MatrixXd::Zero(5 * n, 5 * n);
  const auto D = [](Eigen::Index i) { return i; };
  const auto W = [n](Eigen::Index i) { return n + i; };
  const auto E = [n](Eigen::Index i) { return 2 * n + i; };
  const auto P = [n](Eigen::Index i) { return 3 * n + i; };
  const auto Q = [n](Eigen::Index i) { return 4 * n + i; };

  Eigen::VectorXcd src(n);
  for (Eigen::Index i = 0; i < n; ++i) src(i) = std::polar(op.v(i), op.delta(i));
  const Eigen::VectorXcd s = 1.5 * src.cwiseProduct((y * src).conjugate());

  for (Eigen::Index i = 0; i < n; ++i) {
    const IbrControllerParams& p = spec.ibrs[static_cast<std::size_t>(i)];
    const double m = p.droop.m_rad_s_per_w, nq = p.droop.n_v_per_var;
    const DapiParams& g = p.dapi;
    j(D(i), P(i)) = -m;
    j(D(i), W(i)) = 1.0;
    j(W(i), P(i)) = g.eta * m / g.k_s;
    for (Eigen::Index k = 0; k < n; ++k) {
      j(W(i), W(k)) += -g.a_gain * lap(i, k) / g.k_s;
      const double qr = spec.ibrs[static_cast<std::size_t>(k)].q_ratio_base_var;
      j(E(i), Q(k)) += -g.b_gain_v * lap(i, k) / (qr * g.kappa_s);
    }
    j(W(i), W(i)) += -g.eta / g.k_s;
    j(E(i), Q(i)) += g.xi * nq / g.kappa_s;
    j(E(i), E(i)) = -g.xi / g.kappa_s;
    j(P(i), P(i)) = -kFilterRadS;
    j(Q(i), Q(i)) = -kFilterRadS;
    for (Eigen::Index k = 0; k < n; ++k) {
      const std::complex<double> cross = 1.5 * src(i) * std::conj(y(i, k) * src(k));
      const std::complex<double> i_unit(0.0, 1.0);
      const std::complex<double> ds_ddelta = (i == k ? i_unit * s(i) : 0.0) - i_unit * cross;
      const std::complex<double> ds_dv = (i == k ? s(i) / op.v(i) : 0.0) + cross / op.v(k);
      const double nk = spec.ibrs[static_cast<std::size_t>(k)].droop.n_v_per_var;
      j(P(i), D(k)) += kFilterRadS * ds_ddelta.real();
      j(Q(i), D(k)) += kFilterRadS * ds_ddelta.imag();
      // V_k depends on e_k (+1) and Q_f,k (-n_k).
      j(P(i), E(k)) += kFilterRadS * ds_dv.real();
      j(Q(i), E(k)) += kFilterRadS * ds_dv.imag();
      j(P(i), Q(k)) += -nk * kFilterRadS * ds_dv.real();
      j(Q(i), Q(k)) += -nk * kFilterRadS * ds_dv.imag();
    }
  }
  return j;
}

Eigen::VectorXd state_of(const ReferenceNmg& nmg) {
  const auto n = static_cast<Eigen::Index>(kN);
  Eigen::VectorXd x(5 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& ibr = nmg.snapshot().ibrs[static_cast<std::size_t>(i)];
    x(i) = ibr.state.phase.delta_rad;
    x(n + i) = ibr.state.dapi.omega_secondary_rad_s;
    x(2 * n + i) = ibr.state.dapi.e_v;
    x(3 * n + i) = ibr.measured.p_w;
    x(4 * n + i) = ibr.measured.q_var;
  }
  return x;
}

// Least-squares slope of ln|y| against t: the decay rate where one mode dominates.
double decay_rate(const std::vector<double>& t, const std::vector<double>& y) {
  double st = 0, sl = 0, stt = 0, stl = 0;
  const double count = static_cast<double>(t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    const double l = std::log(std::abs(y[k]));
    st += t[k];
    sl += l;
    stt += t[k] * t[k];
    stl += t[k] * l;
  }
  return -(count * stl - st * sl) / (count * stt - st * st);
}

class ControlDapi : public ::testing::Test {
 protected:
  void SetUp() override {
    spec_ = connected_chain();
    nmg_ = std::make_unique<ReferenceNmg>(spec_);
    nmg_->run_until(60 * kNsPerSecond);  // settle the islanded-to-connected start
    before_step_ = state_of(*nmg_);
    // +2 % load at MG1: small enough for the linearization.
    nmg_->set_load_scale(0, 1.02);
    spec_.network.loads[0].p_w *= 1.02;
    spec_.network.loads[0].q_var *= 1.02;
    const Nanoseconds t_step = nmg_->snapshot().time_ns;
    while (nmg_->snapshot().time_ns < t_step + 80 * kNsPerSecond) {
      nmg_->step();
      t_.push_back(to_seconds(nmg_->snapshot().time_ns - t_step));
      omega_error_.push_back(nmg_->snapshot().ibrs[0].outputs.droop.omega_error_rad_s);
    }
  }
  ReferenceNmgSpec spec_;
  std::unique_ptr<ReferenceNmg> nmg_;
  Eigen::VectorXd before_step_;
  std::vector<double> t_, omega_error_;
};

TEST_F(ControlDapi, RestoresNominalFrequencyAndSharesActivePowerByRating) {
  const auto& ibrs = nmg_->snapshot().ibrs;
  double ratio[kN];
  for (std::size_t i = 0; i < kN; ++i) {
    // 80 s after the step the slowest mode (~0.3/s, see below) has decayed by
    // e^-24: 1e-9 rad/s is far below the 0.06 rad/s sync band, above round-off.
    EXPECT_NEAR(ibrs[i].outputs.droop.omega_error_rad_s, 0.0, 1e-9);
    EXPECT_NEAR(ibrs[i].measured.omega_rad_s, paper::kOmegaStarRadS, 1e-6);
    ratio[i] = ibrs[i].measured.p_w / ibrs[i].outputs.share.p_star_w;
  }
  // m_i P_i* equal => P_i / P_i* equal (1e-9: round-off of the settled loop).
  EXPECT_NEAR(ratio[1], ratio[0], 1e-9);
  EXPECT_NEAR(ratio[2], ratio[0], 1e-9);
  // alpha = 0.25, 0.25, 0.5 of 1515 kW islanded total.
  EXPECT_NEAR(ibrs[2].outputs.share.p_star_w, 0.5 * 1515e3, 1e-6);
}

TEST_F(ControlDapi, ReactiveRatiosMeetTheVoltageTradeoffOfEquationSeven) {
  // At rest eq. (7) reads xi (V_i - V*) = -b sum_j (Q_i/Q_i^r - Q_j/Q_j^r):
  // the Q ratios agree up to the voltage deviation xi trades them against.
  const auto& ibrs = nmg_->snapshot().ibrs;
  const Eigen::MatrixXd lap = testing::laplacian(kN, kChain);
  Eigen::VectorXd r(kN), dv(kN);
  for (std::size_t i = 0; i < kN; ++i) {
    r(static_cast<Eigen::Index>(i)) = ibrs[i].measured.q_var / spec_.ibrs[i].q_ratio_base_var;
    dv(static_cast<Eigen::Index>(i)) = ibrs[i].outputs.droop.v_error_v;
  }
  const Eigen::VectorXd residual = paper::kXi * dv + lap * r;  // b = 1 V
  for (Eigen::Index i = 0; i < residual.size(); ++i) EXPECT_NEAR(residual(i), 0.0, 1e-9);
  // Voltage regulation: the average deviation is zero (sum of eq. 7 over the
  // cluster) and each stays within the paper's +-5 %.
  EXPECT_NEAR(dv.mean(), 0.0, 1e-9);
  for (Eigen::Index i = 0; i < dv.size(); ++i) EXPECT_LT(std::abs(dv(i)), 0.05 * paper::kVStarPeakV);
}

TEST_F(ControlDapi, FrequencyErrorDecaysAtSlowestObservableEigenvalue) {
  // Linearize at the post-step operating point.
  const auto n = static_cast<Eigen::Index>(kN);
  const Eigen::VectorXd x_eq = state_of(*nmg_);
  Operating op{x_eq.head(n), Eigen::VectorXd(n)};
  for (Eigen::Index i = 0; i < n; ++i) op.v(i) = nmg_->snapshot().ibrs[static_cast<std::size_t>(i)].outputs.v_ref_v;
  const Eigen::MatrixXcd y =
      testing::kron_reduce(testing::full_admittance_all_closed(spec_.network), n);
  const Eigen::MatrixXd jac = closed_loop_jacobian(spec_, y, op);
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(jac);
  const Eigen::VectorXcd lambda = eig.eigenvalues();
  const Eigen::MatrixXcd modes = eig.eigenvectors();
  const Eigen::MatrixXcd left = modes.inverse();

  // Residue of each mode in omega_1 - omega* = -m_1 P_f,1 + Omega_1 for the
  // deviation the load step left: the modes this output actually shows.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(5 * n);
  c(3 * n) = -spec_.ibrs[0].droop.m_rad_s_per_w;
  c(n) = 1.0;
  const Eigen::VectorXcd dx0 = (before_step_ - x_eq).cast<std::complex<double>>();
  std::vector<std::pair<double, double>> rate_and_residue;  // (-Re lambda, |residue|)
  double largest = 0.0;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    const double residue = std::abs((c.cast<std::complex<double>>().dot(modes.col(k))) *
                                    left.row(k).dot(dx0.conjugate()));
    rate_and_residue.emplace_back(-lambda(k).real(), residue);
    largest = std::max(largest, residue);
  }
  std::sort(rate_and_residue.begin(), rate_and_residue.end());
  double slowest = 0.0, next = 0.0;
  for (const auto& [rate, residue] : rate_and_residue) {
    if (residue < 1e-4 * largest) continue;  // unobservable or not excited (e.g. rotation)
    if (slowest == 0.0) slowest = rate;
    else if (rate > slowest * 1.01) { next = rate; break; }
  }
  ASSERT_GT(slowest, 0.0);
  ASSERT_GT(next, slowest);

  // Fit the simulated decay where the slowest mode dominates by e^3 over the
  // next one and the signal is still 1e6 above round-off.
  const double t_from = 3.0 / (next - slowest);
  std::vector<double> tw, yw;
  for (std::size_t k = 0; k < t_.size(); ++k) {
    if (t_[k] >= t_from && t_[k] <= t_from + 3.0 / slowest) {
      tw.push_back(t_[k]);
      yw.push_back(omega_error_[k]);
    }
  }
  ASSERT_GT(tw.size(), 100u);
  const double measured = decay_rate(tw, yw);
  std::printf("slowest observable eigenvalue %.5f /s, next %.5f /s, measured %.5f /s (fit %.1f-%.1f s)\n",
              slowest, next, measured, tw.front(), tw.back());
  // The discrete loop (11.1 ms step, one-tick delays on the voltage command
  // and the neighbour values) is not exactly the continuous one; about 1 %
  // apart here (0.412 vs 0.416 /s), 2 % bounds it.
  EXPECT_NEAR(measured, slowest, 0.02 * slowest);
  // And the slowest eigenvalue of the whole loop is not faster than what we saw.
  double overall_slowest = 1e9;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    if (std::abs(lambda(k)) > 1e-6) overall_slowest = std::min(overall_slowest, -lambda(k).real());
  }
  EXPECT_LE(overall_slowest, slowest * 1.0001);
  EXPECT_GT(overall_slowest, 0.0);  // stable
}

}  // namespace
}  // namespace nmg::control
