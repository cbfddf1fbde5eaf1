// Power flow of tiny circuits against their closed-form solutions.
#include "nmg/network/opendss_reader.hpp"
#include "nmg/powerflow/powerflow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>

namespace nmg::powerflow {
namespace {

using C = std::complex<double>;

const double kE = 4160.0 / std::sqrt(3.0);            // source phase voltage, volts
const C kA = std::polar(1.0, -2.0 * std::numbers::pi / 3.0);  // phase-b rotation
// Positive-sequence series impedance source + line of the feeders below, ohms.
const C kZ1 = C(0.0, 1e-4) + C(0.3, 0.6);
// Self and mutual impedances (source + line): Zs = (2 Z1 + Z0) / 3, Zm = (Z0 - Z1) / 3.
const C kZ0 = C(0.0, 1e-4) + C(0.9, 1.8);
const C kZs = (2.0 * kZ1 + kZ0) / 3.0;
const C kZm = (kZ0 - kZ1) / 3.0;

// Stiff source, one balanced uncoupled-in-sequence line without charging, then `load`.
network::Network feeder(const std::string& load) {
  return network::read_opendss_text("New Circuit.t basekv=4.16 bus1=s pu=1 R1=0 X1=0.0001 R0=0 X0=0.0001\n"
                                    "New Line.l bus1=s bus2=b r1=0.3 x1=0.6 r0=0.9 x0=1.8 c1=0 c0=0 length=1\n" +
                                        load,
                                    "analytic.dss");
}

// The fixed point stops when no voltage moves by more than 1e-10 pu; it contracts by a factor
// near |Z I| / |V| (a few %), so the remaining error is of the same order: 1e-8 relative is
// ample margin and far below any engineering tolerance.
constexpr double kRel = 1e-8;

void expect_near(C actual, C expected, const char* what) {
  EXPECT_LT(std::abs(actual - expected), kRel * std::abs(expected)) << what << ": " << actual << " vs " << expected;
}

TEST(PowerFlowAnalytic, ConstantImpedanceWyeLoadIsAVoltageDivider) {
  const PowerFlowResult r = solve(feeder("New Load.z bus1=b phases=3 model=2 kV=4.16 kW=900 kvar=300\n"));
  const C zl = (kE * kE) / std::conj(C(300e3, 100e3));  // per phase, from S at rated voltage
  const C v = kE * zl / (zl + kZ1);
  expect_near(r.at("b", 1).v_volt, v, "phase a");
  expect_near(r.at("b", 2).v_volt, v * kA, "phase b");
  EXPECT_NEAR(r.at("b", 3).magnitude_pu(), std::abs(v) / kE, 1e-8);
}

TEST(PowerFlowAnalytic, ConstantPowerWyeLoadSolvesTheVoltageQuadratic) {
  const PowerFlowResult r = solve(feeder("New Load.pq bus1=b phases=3 model=1 kV=4.16 kW=900 kvar=300\n"));
  // E = V + Z conj(S / V) per phase: x = |V|^2 is the larger root of
  // x^2 + (2a - E^2) x + a^2 + b^2 = 0 with a + jb = Z conj(S).
  const C s(300e3, 100e3);
  const C zs = kZ1 * std::conj(s);
  const double a = zs.real(), b = zs.imag();
  const double p = kE * kE - 2.0 * a;
  const double x = (p + std::sqrt(p * p - 4.0 * (a * a + b * b))) / 2.0;
  EXPECT_NEAR(std::abs(r.at("b", 1).v_volt), std::sqrt(x), kRel * kE);
  EXPECT_NEAR(std::abs(r.at("b", 2).v_volt), std::sqrt(x), kRel * kE);
  // And the load draws exactly S at that voltage.
  const C v = r.at("b", 1).v_volt;
  const C i = (C(kE, 0.0) - v) / kZ1;
  expect_near(v * std::conj(i), s, "load power");
}

TEST(PowerFlowAnalytic, ConstantCurrentLoadDrawsRatedCurrentAtThePowerFactorAngle) {
  const PowerFlowResult r = solve(feeder("New Load.i bus1=b phases=3 model=5 kV=4.16 kW=900 kvar=300\n"));
  // I = |S|/V_rated at angle(V) - phi: E e^{-j theta} = |V| + w, w = Z |I| e^{-j phi}.
  const C s(300e3, 100e3);
  const C w = kZ1 * std::polar(std::abs(s) / kE, -std::arg(s));
  const double v = std::sqrt(kE * kE - w.imag() * w.imag()) - w.real();
  EXPECT_NEAR(std::abs(r.at("b", 1).v_volt), v, kRel * kE);
  EXPECT_NEAR(std::abs(r.at("b", 3).v_volt), v, kRel * kE);
}

TEST(PowerFlowAnalytic, BalancedDeltaLoadEqualsItsWyeEquivalent) {
  const PowerFlowResult r = solve(feeder("New Load.d bus1=b phases=3 conn=delta model=2 kV=4.16 kW=900 kvar=300\n"));
  const C z_delta = (4160.0 * 4160.0) / std::conj(C(300e3, 100e3));
  const C zl = z_delta / 3.0;
  expect_near(r.at("b", 1).v_volt, kE * zl / (zl + kZ1), "phase a");
}

TEST(PowerFlowAnalytic, SinglePhaseLoadCouplesIntoTheUnloadedPhases) {
  const PowerFlowResult r = solve(feeder("New Load.b bus1=b.2 phases=1 model=2 kV=2.4 kW=100 kvar=50\n"));
  // Only phase b carries current: I_b = E_b / (Z_L + Zs), and phase a drops by Zm I_b.
  const C zl = (2400.0 * 2400.0) / std::conj(C(100e3, 50e3));
  const C eb = kE * kA;
  const C ib = eb / (zl + kZs);
  expect_near(r.at("b", 2).v_volt, eb - kZs * ib, "phase b");
  expect_near(r.at("b", 1).v_volt, kE - kZm * ib, "phase a");
}

TEST(PowerFlowAnalytic, ConstantImpedanceOptionTurnsEveryLoadIntoModelTwo) {
  SolveOptions o;
  o.constant_impedance_loads = true;
  const PowerFlowResult r = solve(feeder("New Load.pq bus1=b phases=3 model=1 kV=4.16 kW=900 kvar=300\n"), o);
  const C zl = (kE * kE) / std::conj(C(300e3, 100e3));
  expect_near(r.at("b", 1).v_volt, kE * zl / (zl + kZ1), "phase a");
  EXPECT_EQ(r.iterations, 1);  // linear: the first correction is zero
}

TEST(PowerFlowAnalytic, RegulatorTapScalesTheOutputVoltage) {
  network::Network n = network::read_opendss_text(
      "New Circuit.t basekv=4.16 bus1=s pu=1 R1=0 X1=0.0001 R0=0 X0=0.0001\n"
      "new transformer.r phases=1 windings=2 buses=[s.1 o.1] conns=[wye wye] kvs=[2.402 2.402] kvas=[2000 2000]"
      " XHL=.01 %LoadLoss=0.00001 ppm=0.0\n"
      "new regcontrol.c transformer=r winding=2 vreg=120 band=2 ptratio=20\n",
      "reg.dss");
  network::set_regulator_taps(n, {{"c", 8}});
  const PowerFlowResult r = solve(n);
  // No load: no current, so the output is exactly (1 + 8 * 0.00625) times the input.
  expect_near(r.at("o", 1).v_volt, 1.05 * r.at("s", 1).v_volt, "regulated output");
}

// OpenDSS refers a transformer's per-unit leakage to each winding at its tapped voltage
// (Y_term = A Y_1Volt A^T, A_k = 1 / (VBase_k tap_k)): seen from the tapped winding 2 it is
// z_pu (V2 tap)^2 / S ohms, 21 % more than at rated turns for tap 1.1.
TEST(PowerFlowAnalytic, RegulatorLeakageIsReferredToTheTappedWindingVoltage) {
  network::Network n = network::read_opendss_text(
      "New Circuit.t basekv=4.16 bus1=s pu=1 R1=0 X1=0.0001 R0=0 X0=0.0001\n"
      "new transformer.r phases=1 windings=2 buses=[s.1 o.1] conns=[wye wye] kvs=[2.4 2.4] kvas=[100 100]"
      " XHL=10 %LoadLoss=4 ppm=0.0\n"
      "new regcontrol.c transformer=r winding=2\n"
      "New Load.l bus1=o.1 phases=1 kV=2.4 kW=50 kvar=0 model=2\n",
      "reg.dss");
  network::set_regulator_taps(n, {{"c", 16}});  // tap 1.1
  const PowerFlowResult r = solve(n);
  const double tap = 1.1, v = 2400.0;
  const C z_leak = C(0.04, 0.10) * (v * tap) * (v * tap) / 100e3;
  const C z_load = v * v / 50e3;
  const C v_open = tap * r.at("s", 1).v_volt;  // the ideal ratio's output
  expect_near(r.at("o", 1).v_volt, v_open * z_load / (z_load + z_leak), "loaded regulator output");
}

TEST(PowerFlowAnalytic, DeltaWyeStepDownLagsByThirtyDegrees) {
  const network::Network n = network::read_opendss_text(
      "New Circuit.t basekv=12.47 bus1=h pu=1 R1=0 X1=0.0001 R0=0 X0=0.0001\n"
      "New Transformer.x phases=3 windings=2 buses=[h lo] conns=[delta wye] kvs=[12.47 4.16] kvas=[500 500]"
      " xhl=6 %r=1 ppm=0\n",
      "dy.dss");
  const PowerFlowResult r = solve(n);
  // ANSI (OpenDSS default): the low side lags the high side by 30 degrees, ratio 4.16/12.47 line to line.
  const C expected = std::polar(12470.0 / std::sqrt(3.0) * 4.16 / 12.47, -std::numbers::pi / 6.0);
  expect_near(r.at("lo", 1).v_volt, expected, "low-side phase a");
  EXPECT_NEAR(r.at("lo", 1).magnitude_pu(), 1.0, 1e-8);
}

TEST(PowerFlowAnalytic, UngroundedWindingWithoutAntiFloatShuntIsAClearError) {
  const network::Network n = network::read_opendss_text(
      "New Circuit.t basekv=4.16 bus1=h\n"
      "New Transformer.x phases=3 windings=2 buses=[h lo] conns=[delta delta] kvs=[4.16 0.48] kvas=[150 150]"
      " ppm=0\n",
      "float.dss");
  EXPECT_THROW(solve(n), std::runtime_error);
}

TEST(PowerFlowAnalytic, NetworkWithoutSourceIsAnError) {
  const network::Network n = network::read_opendss_text("New Line.l bus1=a bus2=b r1=1 x1=1\n", "nosource.dss");
  EXPECT_THROW(solve(n), std::runtime_error);
}

}  // namespace
}  // namespace nmg::powerflow
