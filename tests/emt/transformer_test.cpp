// Transformer ratio, leakage and phase shift against the equivalent-circuit theory.
#include <gtest/gtest.h>

#include "emt_test_support.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/transformer.hpp"

namespace nmg::emt::test {
namespace {

using C = std::complex<double>;

// Runs 0.5 s from rest (all modes here decay within ms, magnetizing excepted, see
// below) and returns the fundamental phasors of the given nodes over the last cycle.
std::vector<C> steady_phasors(Simulation& sim, const std::vector<NodeIndex>& nodes) {
  for (int k = 0; k < 24000; ++k) sim.step();
  std::vector<std::vector<double>> v(nodes.size());
  const double t0 = sim.time_s() + sim.step_s();
  for (int k = 0; k < 800; ++k) {
    sim.step();
    for (std::size_t n = 0; n < nodes.size(); ++n) v[n].push_back(sim.node_voltage_v(nodes[n]));
  }
  std::vector<C> out;
  for (const auto& samples : v) out.push_back(fundamental_phasor(samples, t0, kStep800, kF60));
  return out;
}

// Trapezoidal warping of the leakage reactance, (wh)^2/12; tolerance 10 times.
const double kTol = 10.0 * trapezoidal_relative_error(kW60 * kStep800);

// Single-phase 4160 / 480 V, 50 kVA, x = 6 %, r = 1 % per winding, tap 1.025 on the LV
// winding, resistive load. Referred to the HV side with a = 480 * 1.025 / 4160:
// V2' = V1 Z_L' / (R1 + R2' + jX + Z_L'), V2 = a V2'.
TEST(Transformer, TappedSinglePhaseLoadedVoltageMatchesEquivalentCircuit) {
  constexpr double s_va = 50e3, v1 = 4160, v2 = 480, tap2 = 1.025, x_pu = 0.06, r_pu = 0.01, r_load = 5.0;
  Circuit c;
  const NodeIndex hv = c.add_node("hv"), lv = c.add_node("lv");
  const C e = std::polar(v1 * std::sqrt(2.0), 0.3);
  c.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{hv}, Nodes<1>{kGround}, CVec<1>(e), kF60);
  TransformerParameters<2> p;
  p.phases = 1;
  p.rated_va = s_va;
  p.windings[0] = {WindingConnection::wye, {hv, kGround, kGround}, kGround, v1, 1.0, r_pu};
  p.windings[1] = {WindingConnection::wye, {lv, kGround, kGround}, kGround, v2, tap2, r_pu};
  p.x_pu = {x_pu};
  c.add<Transformer<2>>("t", p);
  c.add<ImpedanceLoad<1>>("load", wye_terminals<1>({lv}, kGround), std::array{PhaseImpedance{r_load}});
  Simulation sim(std::move(c), {kStep800});

  // Per-unit impedances are referred to each winding at its tap, as OpenDSS does (Y_term =
  // A Y_1Volt A^T, A_k = 1 / (VBase_k tap_k)): winding 2's r is r_pu (V2 tap2)^2 / S ohms.
  const double z1 = v1 * v1 / s_va, z2 = (v2 * tap2) * (v2 * tap2) / s_va, a = v2 * tap2 / v1;
  const C z_series = r_pu * z1 + r_pu * z2 / (a * a) + C(0, x_pu * z1);
  const C z_load = r_load / (a * a);
  const C v2_expected = a * e * z_load / (z_series + z_load);
  const C v2_emt = steady_phasors(sim, {lv})[0];
  report("1-phase tapped transformer LV voltage rel error", rel_error(v2_emt, v2_expected), kTol);
  EXPECT_LT(rel_error(v2_emt, v2_expected), kTol);
  EXPECT_GT(std::abs(v2_expected) / std::abs(a * e), 0.95);  // a realistic load, a few % regulation
}

// Delta 4160 V (source side) / grounded wye 480 V, balanced resistive load. Each leg is
// a single-phase unit across a line-to-line voltage of the ideal source, so with the
// delta winding of leg a across a-b the wye phase a follows V_ab = sqrt(3) V_a at +30
// degrees (and at -30 degrees across a-c), times the leg's regulation factor.
void check_delta_wye(WindingConnection delta, double expected_shift_deg) {
  constexpr double s_va = 300e3, v1 = 4160, v2 = 480, x_pu = 0.05, r_load = 1.0;
  Circuit c;
  const Nodes<3> hv = c.add_three_phase_bus("hv"), lv = c.add_three_phase_bus("lv");
  const CVec<3> e = balanced_phasors(v1, 0.2);
  c.add<SinusoidalVoltageSource<3>>("e", hv, ground_nodes<3>(), e, kF60);
  TransformerParameters<2> p;
  p.rated_va = s_va;
  p.windings[0] = {delta, hv, kGround, v1, 1.0, 0.0};
  p.windings[1] = {WindingConnection::wye, lv, kGround, v2, 1.0, 0.0};
  p.x_pu = {x_pu};
  p.x_magnetizing_pu = 1000.0;
  c.add<Transformer<2>>("t", p);
  c.add<ImpedanceLoad<3>>("load", wye_terminals<3>(lv, kGround),
                          std::array{PhaseImpedance{r_load}, PhaseImpedance{r_load}, PhaseImpedance{r_load}});
  Simulation sim(std::move(c), {kStep800});
  const std::vector<C> v_lv = steady_phasors(sim, {lv[0], lv[1], lv[2]});

  // Leg a: winding 1 across the source's line-to-line voltage (the ideal source fixes
  // it, so magnetizing current does not change the LV side), winding 2 to the load.
  const double z1_leg = v1 * v1 / (s_va / 3), a = (v2 / std::sqrt(3.0)) / v1;
  const C regulation = (r_load / (a * a)) / (r_load / (a * a) + C(0, x_pu * z1_leg));
  const double tol = kTol;
  for (int k = 0; k < 3; ++k) {
    const C v_winding = delta == WindingConnection::delta_ab ? e[k] - e[(k + 1) % 3] : e[k] - e[(k + 2) % 3];
    const C expected = a * v_winding * regulation;
    report("delta/wye LV phase " + std::to_string(k) + " rel error", rel_error(v_lv[static_cast<std::size_t>(k)], expected), tol);
    EXPECT_LT(rel_error(v_lv[static_cast<std::size_t>(k)], expected), tol);
    // The claim itself: ratio of rated line voltages and the 30 degree shift.
    const C ratio = v_lv[static_cast<std::size_t>(k)] / e[k] / regulation;
    EXPECT_NEAR(std::abs(ratio), v2 / v1, 1e-4 * v2 / v1);
    EXPECT_NEAR(std::arg(ratio) * 180.0 / kPi, expected_shift_deg, 1e-3);
  }
}

TEST(Transformer, DeltaAbToGroundedWyeLeadsBy30DegreesAtRatedRatio) { check_delta_wye(WindingConnection::delta_ab, 30.0); }
TEST(Transformer, DeltaAcToGroundedWyeLagsBy30DegreesAtRatedRatio) { check_delta_wye(WindingConnection::delta_ac, -30.0); }

// No load with a magnetizing branch behind R1: V2 = (n2/n1) V1 jXm / (R1 + jXm). The
// source is a cosine from rest, so the flux starts without DC offset.
TEST(Transformer, NoLoadRatioIncludesMagnetizingDropAcrossWindingResistance) {
  constexpr double s_va = 1e6, v1 = 480, v2 = 4160, r_pu = 0.02, xm_pu = 20.0;
  Circuit c;
  const NodeIndex lv = c.add_node("lv"), hv = c.add_node("hv");
  const C e = std::polar(v1 * std::sqrt(2.0), 0.0);
  c.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{lv}, Nodes<1>{kGround}, CVec<1>(e), kF60);
  TransformerParameters<2> p;
  p.phases = 1;
  p.rated_va = s_va;
  p.windings[0] = {WindingConnection::wye, {lv, kGround, kGround}, kGround, v1, 1.0, r_pu};
  p.windings[1] = {WindingConnection::wye, {hv, kGround, kGround}, kGround, v2, 1.0, 0.0};
  p.x_pu = {0.05};
  p.x_magnetizing_pu = xm_pu;
  c.add<Transformer<2>>("t", p);
  Simulation sim(std::move(c), {kStep800});
  // Initialize from the expected phasors: the magnetizing mode (tau = Xm/(w R1) = 2.7 s)
  // would otherwise keep the h/2 start-up offset for seconds.
  const C expected = (v2 / v1) * e * C(0, xm_pu) / (r_pu + C(0, xm_pu));
  const std::vector<C> v0 = {e, expected};
  sim.initialize_from_phasors(v0, kF60);
  const C v_hv = steady_phasors(sim, {hv})[0];
  report("no-load ratio rel error", rel_error(v_hv, expected), kTol);
  EXPECT_LT(rel_error(v_hv, expected), kTol);
  EXPECT_GT(rel_error(expected, (v2 / v1) * e), 10 * kTol);  // the drop (1e-3) is resolved
}

// Three windings 4160 / 480 / 240 V with x12, x13, x23; load on winding 2, winding 3
// open. Star equivalent on the winding-1 base: X1 = (x12 + x13 - x23)/2, X2 = (x12 +
// x23 - x13)/2; I' = V1 / (jX1 + jX2 + Z_L'), V2' = I' Z_L', V3' = V1 - jX1 I'.
TEST(Transformer, ThreeWindingVoltagesMatchStarEquivalent) {
  constexpr double s_va = 100e3, v1 = 4160, v2 = 480, v3 = 240, x12 = 0.06, x13 = 0.08, x23 = 0.05, r_load = 3.0;
  Circuit c;
  const NodeIndex n1 = c.add_node("w1"), n2 = c.add_node("w2"), n3 = c.add_node("w3");
  const C e = std::polar(v1 * std::sqrt(2.0), 0.0);
  c.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{n1}, Nodes<1>{kGround}, CVec<1>(e), kF60);
  TransformerParameters<3> p;
  p.phases = 1;
  p.rated_va = s_va;
  p.windings[0] = {WindingConnection::wye, {n1, kGround, kGround}, kGround, v1, 1.0, 0.0};
  p.windings[1] = {WindingConnection::wye, {n2, kGround, kGround}, kGround, v2, 1.0, 0.0};
  p.windings[2] = {WindingConnection::wye, {n3, kGround, kGround}, kGround, v3, 1.0, 0.0};
  p.x_pu = {x12, x13, x23};
  c.add<Transformer<3>>("t", p);
  c.add<ImpedanceLoad<1>>("load", wye_terminals<1>({n2}, kGround), std::array{PhaseImpedance{r_load}});
  Simulation sim(std::move(c), {kStep800});
  const std::vector<C> v = steady_phasors(sim, {n2, n3});

  const double z1 = v1 * v1 / s_va;
  const C jx1 = C(0, (x12 + x13 - x23) / 2 * z1), jx2 = C(0, (x12 + x23 - x13) / 2 * z1);
  const C z_load = r_load * (v1 / v2) * (v1 / v2);
  const C i_referred = e / (jx1 + jx2 + z_load);
  const C v2_expected = i_referred * z_load * (v2 / v1);
  const C v3_expected = (e - jx1 * i_referred) * (v3 / v1);
  report("3-winding w2 rel error", rel_error(v[0], v2_expected), kTol);
  report("3-winding w3 rel error", rel_error(v[1], v3_expected), kTol);
  EXPECT_LT(rel_error(v[0], v2_expected), kTol);
  EXPECT_LT(rel_error(v[1], v3_expected), kTol);
}

// A tap change in a running simulation (restamp + refactor) reaches the steady state of
// a transformer built with that tap.
TEST(Transformer, TapChangeWhileRunningMatchesTransformerBuiltWithThatTap) {
  auto build = [](double tap2, Transformer<2>** xf, NodeIndex* lv_node) {
    Circuit c;
    const NodeIndex hv = c.add_node("hv"), lv = c.add_node("lv");
    c.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{hv}, Nodes<1>{kGround}, CVec<1>(std::polar(5883.0, 0.0)), kF60);
    TransformerParameters<2> p;
    p.phases = 1;
    p.rated_va = 50e3;
    p.windings[0] = {WindingConnection::wye, {hv, kGround, kGround}, kGround, 4160.0, 1.0, 0.01};
    p.windings[1] = {WindingConnection::wye, {lv, kGround, kGround}, kGround, 480.0, tap2, 0.01};
    p.x_pu = {0.06};
    *xf = &c.add<Transformer<2>>("t", p);
    c.add<ImpedanceLoad<1>>("load", wye_terminals<1>({lv}, kGround), std::array{PhaseImpedance{5.0}});
    *lv_node = lv;
    return std::make_unique<Simulation>(std::move(c), SimulationOptions{kStep800});
  };
  Transformer<2>* changed = nullptr;
  Transformer<2>* reference = nullptr;
  NodeIndex lv_changed = 0, lv_reference = 0;
  auto sim = build(1.0, &changed, &lv_changed);
  auto ref = build(1.05, &reference, &lv_reference);
  for (int k = 0; k < 2000; ++k) sim->step();
  changed->set_tap(1, 1.05);
  const C v_changed = steady_phasors(*sim, {lv_changed})[0];
  const C v_reference = steady_phasors(*ref, {lv_reference})[0];
  EXPECT_EQ(sim->stats().refactorizations, 1);
  report("tap change vs built with tap rel difference", rel_error(v_changed, v_reference), 1e-9);
  EXPECT_LT(rel_error(v_changed, v_reference), 1e-9);
  EXPECT_GT(std::abs(v_changed) / std::abs(steady_phasors(*build(1.0, &reference, &lv_reference), {lv_reference})[0]), 1.04);
}

}  // namespace
}  // namespace nmg::emt::test
