// OpenDSS's load models (Load.pas, docs/network.md) against their closed-form power at a
// voltage: each model's own law inside the band, impedances outside it, continuity at the edges.
#include "nmg/powerflow/load_models.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace nmg::powerflow {
namespace {

using Complex = std::complex<double>;
using network::LoadModel;

const double kVBase = 1000.0;
const Complex kS(1000.0, 500.0);  // at kVBase
constexpr double kRel = 1e-12;

network::Load load(LoadModel model) {
  network::Load l;
  l.model = model;
  return l;
}

// Power the piece draws at `pu` of its rated voltage (at an arbitrary angle: none of the laws
// depends on it).
Complex power_at(const network::Load& l, double pu) {
  const Complex v = std::polar(pu * kVBase, 0.7);
  return v * std::conj(load_piece_current(l, kS, kVBase, v));
}

void expect_power(const Complex& got, double p, double q) {
  EXPECT_NEAR(got.real(), p, kRel * std::abs(kS)) << got;
  EXPECT_NEAR(got.imag(), q, kRel * std::abs(kS)) << got;
}

TEST(LoadModels, EveryModelDrawsItsRatedPowerAtRatedVoltage) {
  for (int m = 1; m <= 8; ++m) {
    network::Load l = load(static_cast<LoadModel>(m));
    l.zipv = {0.2, 0.3, 0.5, 0.1, 0.6, 0.3, 0.0};
    expect_power(power_at(l, 1.0), kS.real(), kS.imag());
  }
}

TEST(LoadModels, InsideTheBandEachModelFollowsItsOwnLaw) {
  const double u = 0.97;
  expect_power(power_at(load(LoadModel::constant_power), u), 1000.0, 500.0);
  expect_power(power_at(load(LoadModel::constant_impedance), u), 1000.0 * u * u, 500.0 * u * u);
  expect_power(power_at(load(LoadModel::constant_p_quadratic_q), u), 1000.0, 500.0 * u * u);
  expect_power(power_at(load(LoadModel::constant_current), u), 1000.0 * u, 500.0 * u);
  expect_power(power_at(load(LoadModel::constant_p_fixed_q), u), 1000.0, 500.0);
  expect_power(power_at(load(LoadModel::constant_p_fixed_x), u), 1000.0, 500.0 * u * u);
  network::Load e = load(LoadModel::exponential);  // defaults CVRwatts 1, CVRvars 2
  expect_power(power_at(e, u), 1000.0 * u, 500.0 * u * u);
  e.cvr_watts = 0.8;
  e.cvr_vars = 3.0;
  expect_power(power_at(e, u), 1000.0 * std::pow(u, 0.8), 500.0 * std::pow(u, 3.0));
  e.cvr_vars = 1.7;
  expect_power(power_at(e, u), 1000.0 * std::pow(u, 0.8), 500.0 * std::pow(u, 1.7));
  network::Load z = load(LoadModel::zipv);
  z.zipv = {0.2, 0.3, 0.5, 0.1, 0.6, 0.3, 0.0};
  expect_power(power_at(z, u), 1000.0 * (0.2 * u * u + 0.3 * u + 0.5), 500.0 * (0.1 * u * u + 0.6 * u + 0.3));
}

TEST(LoadModels, AboveVmaxTheyBecomeTheImpedanceOfTheBandEdge) {
  const double u = 1.1, vmax = 1.05;
  const double z = (u / vmax) * (u / vmax);
  expect_power(power_at(load(LoadModel::constant_power), u), 1000.0 * z, 500.0 * z);
  expect_power(power_at(load(LoadModel::exponential), u), 1000.0 * z, 500.0 * z);
  expect_power(power_at(load(LoadModel::constant_current), u), 1000.0 * u * u / vmax, 500.0 * u * u / vmax);
  // Fixed Q and fixed X: P as the edge impedance, Q as the nominal reactance.
  expect_power(power_at(load(LoadModel::constant_p_fixed_q), u), 1000.0 * z, 500.0 * u * u);
  network::Load l = load(LoadModel::constant_power);
  l.vmax_pu = 1.2;  // a wider band keeps the law
  expect_power(power_at(l, u), 1000.0, 500.0);
}

TEST(LoadModels, BelowVlowEveryModelIsItsNominalAdmittance) {
  for (int m = 1; m <= 8; ++m) {
    network::Load l = load(static_cast<LoadModel>(m));
    l.zipv = {0.2, 0.3, 0.5, 0.1, 0.6, 0.3, 0.0};
    expect_power(power_at(l, 0.4), 1000.0 * 0.16, 500.0 * 0.16);
  }
}

// Between vlowpu and vminpu OpenDSS blends linearly in current: continuous at both edges for
// the models whose law is constant power or current at vminpu.
TEST(LoadModels, TheLowVoltageBlendIsContinuousAtBothEdges) {
  for (LoadModel m : {LoadModel::constant_power, LoadModel::constant_current, LoadModel::zipv}) {
    network::Load l = load(m);
    l.zipv = {0.2, 0.3, 0.5, 0.1, 0.6, 0.3, 0.0};
    for (double edge : {l.vlow_pu, l.vmin_pu}) {
      const Complex below = power_at(l, edge * (1.0 - 1e-9)), above = power_at(l, edge * (1.0 + 1e-9));
      EXPECT_NEAR(std::abs(below - above), 0.0, 1e-5 * std::abs(kS)) << static_cast<int>(m) << " at " << edge;
    }
  }
  // Halfway between, a constant-power load draws the mean of the two edge currents.
  const network::Load pq = load(LoadModel::constant_power);
  const double mid = 0.5 * (pq.vlow_pu + pq.vmin_pu);
  const double i_low = pq.vlow_pu, i_95 = 1.0 / pq.vmin_pu;  // |I| in pu of |S| / Vbase
  EXPECT_NEAR(std::abs(power_at(pq, mid)) / std::abs(kS), mid * 0.5 * (i_low + i_95), kRel);
}

// Models 3 and 4 share model 1's blend below vminpu, so their Q jumps there, as in OpenDSS:
// from Q0 vminpu^2 just above to Q0 just below.
TEST(LoadModels, QuadraticQModelsJumpAtVminAsInOpenDss) {
  for (LoadModel m : {LoadModel::constant_p_quadratic_q, LoadModel::exponential}) {
    const network::Load l = load(m);
    const double edge = l.vmin_pu;
    EXPECT_NEAR(power_at(l, edge * (1.0 + 1e-12)).imag(), 500.0 * edge * edge, 1e-6);
    EXPECT_NEAR(power_at(l, edge * (1.0 - 1e-12)).imag(), 500.0, 1e-6);
  }
}

TEST(LoadModels, ZipvCutOffDropsTheLoadBelowItsVoltage) {
  network::Load z = load(LoadModel::zipv);
  z.zipv = {0.2, 0.3, 0.5, 0.1, 0.6, 0.3, 0.7};
  EXPECT_LT(std::abs(power_at(z, 0.65)), 1e-12 * std::abs(kS));
  expect_power(power_at(z, 1.0), 1000.0, 500.0);  // tanh(150): 1 to double precision
}

}  // namespace
}  // namespace nmg::powerflow
