// Critical damping adjustment (Marti & Lin 1989) across switching events, against the
// analytic answers: a breaker closing between two charged capacitors (charge
// conservation, then an RC decay) and a breaker chopping an inductor current. Each
// scenario also runs trapezoidal throughout (SwitchingDamping::none), which must fail
// the damped assertions: it rings step to step.
#include <gtest/gtest.h>

#include <cmath>

#include "emt_test_support.hpp"
#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/controlled_source.hpp"

namespace nmg::emt::test {
namespace {

using C = std::complex<double>;

// e1 -- r1 -- a (c1 to ground) --breaker-- b (c2 to ground) -- r2 -- e2, DC, in its
// open steady state (c1 at about e1, c2 at about e2); then the breaker closes.
struct CapacitorClosing {
  static constexpr double e1_v = 1000.0, e2_v = 400.0, r1_ohm = 100.0, r2_ohm = 100.0;
  static constexpr double c1_f = 10e-6, c2_f = 20e-6, h_s = 20e-6;
  static constexpr int open_steps = 5, closed_steps = 200;

  std::vector<double> c1_current_a, a_voltage_v;  // after each step from the closing on
  double va0_v = 0.0, vb0_v = 0.0;                  // capacitor voltages at the closing
  SolverStats stats;

  explicit CapacitorClosing(SwitchingDamping damping) {
    const BreakerParameters bp{};
    Circuit circuit;
    const NodeIndex s1 = circuit.add_node("s1"), a = circuit.add_node("a"), b = circuit.add_node("b"),
                    s2 = circuit.add_node("s2");
    circuit.add<ControlledSource<1>>("e1", SourceKind::voltage, Nodes<1>{s1}, Nodes<1>{kGround})
        .set_value(Vec<1>::Constant(e1_v));
    circuit.add<ControlledSource<1>>("e2", SourceKind::voltage, Nodes<1>{s2}, Nodes<1>{kGround})
        .set_value(Vec<1>::Constant(e2_v));
    circuit.add<Resistor>("r1", s1, a, r1_ohm);
    circuit.add<Resistor>("r2", s2, b, r2_ohm);
    auto& c1 = circuit.add<Capacitor>("c1", a, kGround, c1_f);
    circuit.add<Capacitor>("c2", b, kGround, c2_f);
    auto& brk = circuit.add<Breaker<1>>("brk", Nodes<1>{a}, Nodes<1>{b}, false, bp);
    Simulation sim(std::move(circuit), {.step_s = h_s, .switching_damping = damping});
    // DC steady state with the open breaker's 1 MOhm leak (phasors at 0 Hz).
    const double leak_a = (e1_v - e2_v) / (r1_ohm + bp.open_r_ohm + r2_ohm);
    va0_v = e1_v - r1_ohm * leak_a;
    vb0_v = e2_v + r2_ohm * leak_a;
    sim.initialize_from_phasors(std::vector<C>{e1_v, va0_v, vb0_v, e2_v}, 0.0);
    for (int k = 0; k < open_steps; ++k) sim.step();
    sim.set_switch(brk, true);
    for (int k = 0; k < closed_steps; ++k) {
      sim.step();
      c1_current_a.push_back(c1.current_a());
      a_voltage_v.push_back(sim.node_voltage_v(a));
    }
    stats = sim.stats();
  }

  // Closed at t* = t_n: the capacitors share their charge at once, v0 = (c1 va + c2 vb) /
  // (c1 + c2), then decay towards the sources' Thevenin voltage with tau = (r1||r2)(c1+c2).
  static double tau_s() { return (r1_ohm * r2_ohm / (r1_ohm + r2_ohm)) * (c1_f + c2_f); }
  static double final_v() { return (e1_v / r1_ohm + e2_v / r2_ohm) / (1.0 / r1_ohm + 1.0 / r2_ohm); }
  double shared_v() const { return (c1_f * va0_v + c2_f * vb0_v) / (c1_f + c2_f); }
  double analytic_v(int steps_after_closing) const {
    const double t = steps_after_closing * h_s;
    return final_v() + (shared_v() - final_v()) * std::exp(-t / tau_s());
  }
  // The fast mode: the capacitors in series through the closed pole.
  static double series_f() { return c1_f * c2_f / (c1_f + c2_f); }
  static double tau_fast_s() { return BreakerParameters{}.closed_r_ohm * series_f(); }
  // Trapezoidal throughout, the fast mode (z = -(1 - 4 tau_fast/h), ~ -1) carries the
  // charge exchanged in one step, series_f |va - vb| (2/h): it alternates by that much.
  double undamped_ringing_a() const { return series_f() * std::abs(va0_v - vb0_v) * 2.0 / h_s; }
};

// The damped residue. Two backward-Euler half steps keep z^2 of the fast mode in the
// capacitor voltages, z = (1 + h / 2 tau_fast)^-1 (6.7e-4 here), but a capacitor current
// is the derivative over the second half step, which still sees the first one's residue
// decay: it keeps z of the undamped ringing, and the trapezoidal steps after it carry
// that on. Tolerance: twice that.
double damped_ringing_tolerance(double undamped, double tau_fast_s, double h_s) {
  return 2.0 * undamped / (1.0 + h_s / (2.0 * tau_fast_s));
}

TEST(CriticalDamping, BreakerClosingOntoChargedCapacitorDoesNotRing) {
  const CapacitorClosing cda(SwitchingDamping::critical_damping_adjustment);
  const double undamped = cda.undamped_ringing_a();
  const double tol = damped_ringing_tolerance(undamped, CapacitorClosing::tau_fast_s(), CapacitorClosing::h_s);
  const double amplitude = alternating_amplitude(cda.c1_current_a, 1);
  report("CDA: (-1)^n amplitude of the c1 current, A (undamped " + std::to_string(undamped) + " A)", amplitude, tol);
  EXPECT_LT(amplitude, tol);
  EXPECT_EQ(cda.stats.critically_damped_steps, 1);
  EXPECT_EQ(cda.stats.refactorizations, 1);
}

TEST(CriticalDamping, TrapezoidalThroughoutRingsAfterTheSameClosing) {
  const CapacitorClosing trap(SwitchingDamping::none);
  const double undamped = trap.undamped_ringing_a();
  const double tol = damped_ringing_tolerance(undamped, CapacitorClosing::tau_fast_s(), CapacitorClosing::h_s);
  const double amplitude = alternating_amplitude(trap.c1_current_a, 1);
  const double late = alternating_amplitude({trap.c1_current_a.end() - 20, trap.c1_current_a.end()}, 1);
  report("none: (-1)^n amplitude of the c1 current, A (last 20 steps: " + std::to_string(late) + " A)", amplitude, tol);
  // The undamped ringing, failing the damped tolerance by 1/(2z): at every step, for as
  // long as it is recorded.
  EXPECT_NEAR(amplitude, undamped, 0.05 * undamped);
  EXPECT_GT(late, 0.5 * undamped);
  EXPECT_GT(amplitude, 100.0 * tol);
  EXPECT_EQ(difference_sign_changes(trap.c1_current_a, 1), CapacitorClosing::closed_steps - 2);
  EXPECT_EQ(trap.stats.critically_damped_steps, 0);
}

TEST(CriticalDamping, ClosingConservesChargeThenDecaysAsAnalyticRc) {
  const CapacitorClosing cda(SwitchingDamping::critical_damping_adjustment);
  double err = 0.0;
  for (std::size_t k = 0; k < cda.a_voltage_v.size(); ++k) {
    err = std::max(err, std::abs(cda.a_voltage_v[k] - cda.analytic_v(static_cast<int>(k) + 1)));
  }
  // The two backward-Euler half steps err by (h/tau)^2 / 4 of the decaying part (their
  // factor (1 + h/2tau)^-2 against exp(-h/tau)), the trapezoidal steps after them by
  // (h/tau)^2 / 12; the model merges a and b, which the 1 mOhm breaker keeps apart by
  // r_brk (e1 - v_final) / r1. Tolerance: twice their sum.
  const double h_over_tau = CapacitorClosing::h_s / CapacitorClosing::tau_s();
  const double decaying_v = std::abs(cda.shared_v() - CapacitorClosing::final_v());
  const double breaker_drop_v = BreakerParameters{}.closed_r_ohm * std::abs(CapacitorClosing::e1_v - cda.shared_v()) /
                                CapacitorClosing::r1_ohm;
  const double tol = 2.0 * (decaying_v * h_over_tau * h_over_tau * (0.25 + 1.0 / 12.0) + breaker_drop_v);
  report("CDA: node a vs charge conservation + RC decay, max error V (shared " + std::to_string(cda.shared_v()) +
             " V)",
         err, tol);
  EXPECT_LT(err, tol);
}

// e (60 Hz) -- r -- l -- m, breaker m to ground (a line's inductance feeding a load
// current through a breaker). The breaker opens at the current peak: the whole current
// is chopped. l and the open breaker's 1 MOhm have tau_f = l / r_open = 0.3 ns, so at the
// step's resolution the answer is the open steady state from the first sample on,
// i = e / (r + j w l + r_open). Trapezoidal throughout, the fast mode alternates the
// chopped current i0 in l and the breaker voltage by (2 l / h) i0 = 20 kV. No stray capacitance across the contacts: with the 1 MOhm
// model any stray above l / 4 r_open^2 (1e-16 F here) makes an undamped ring at hundreds
// of MHz that no step resolves and whose samples mean nothing; the 1 MOhm is the chopped
// current's path. The damped residue: z = (1 + h / 2 tau_f)^-1 = 3e-5 of that ringing, as
// for the capacitor currents above: the breaker voltage, l di/dt, is a derivative too.
struct InductorChop {
  static constexpr double e_peak_v = 3400.0, r_ohm = 5.0, l_h = 0.3e-3, h_s = 20e-6;
  static constexpr int open_steps = 300;
  static double tau_fast_s() { return l_h / BreakerParameters{}.open_r_ohm; }
  double undamped_ringing_v() const { return 2.0 * l_h / h_s * chopped_a; }

  std::vector<double> breaker_voltage_v, inductor_current_a;
  std::vector<double> analytic_voltage_v, analytic_current_a;
  double chopped_a = 0.0, open_peak_a = 0.0;

  explicit InductorChop(SwitchingDamping damping) {
    const BreakerParameters bp{};
    Circuit circuit;
    const NodeIndex s = circuit.add_node("s"), x = circuit.add_node("x"), m = circuit.add_node("m");
    circuit.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{s}, Nodes<1>{kGround}, CVec<1>(C(e_peak_v)), kF60);
    circuit.add<Resistor>("r", s, x, r_ohm);
    auto& l = circuit.add<Inductor>("l", x, m, l_h);
    auto& brk = circuit.add<Breaker<1>>("brk", Nodes<1>{m}, Nodes<1>{kGround}, true, bp);
    Simulation sim(std::move(circuit), {.step_s = h_s, .switching_damping = damping});
    auto current = [&](double r_breaker_ohm) { return e_peak_v / (r_ohm + C(0.0, kW60 * l_h) + r_breaker_ohm); };
    const C i_closed = current(bp.closed_r_ohm);
    sim.initialize_from_phasors(std::vector<C>{e_peak_v, e_peak_v - r_ohm * i_closed, bp.closed_r_ohm * i_closed}, kF60);
    chopped_a = std::abs(i_closed);
    // Open near the current peak of a later cycle: arg(i) + w t = 2 pi k.
    const auto chop_step = static_cast<int>(std::round((4.0 * kPi - std::arg(i_closed)) / kW60 / h_s));
    for (int k = 0; k < chop_step; ++k) sim.step();
    sim.set_switch(brk, false);
    const C i_open = current(bp.open_r_ohm), v_open = bp.open_r_ohm * i_open;
    open_peak_a = std::abs(i_open);
    for (int k = 0; k < open_steps; ++k) {
      sim.step();
      const double t = sim.time_s();
      breaker_voltage_v.push_back(sim.node_voltage_v(m));
      inductor_current_a.push_back(l.current_a());
      analytic_voltage_v.push_back((v_open * std::polar(1.0, kW60 * t)).real());
      analytic_current_a.push_back((i_open * std::polar(1.0, kW60 * t)).real());
    }
  }
};

TEST(CriticalDamping, ChoppedInductorCurrentDoesNotRing) {
  const InductorChop cda(SwitchingDamping::critical_damping_adjustment);
  const InductorChop trap(SwitchingDamping::none);
  // Tolerance on the (-1)^n voltage: twice the damped residue (0.6 V), and below 1e-3 of
  // the source peak (a 60 Hz wave has (w h)^2 / 4 = 1.4e-5 of its peak).
  const double undamped = cda.undamped_ringing_v();
  const double tol = damped_ringing_tolerance(undamped, InductorChop::tau_fast_s(), InductorChop::h_s);
  ASSERT_LT(tol, 1e-3 * InductorChop::e_peak_v);
  const double cda_amplitude = alternating_amplitude(cda.breaker_voltage_v, 1);
  const double trap_amplitude = alternating_amplitude(trap.breaker_voltage_v, 1);
  const double trap_late = alternating_amplitude({trap.breaker_voltage_v.end() - 20, trap.breaker_voltage_v.end()}, 1);
  report("CDA: (-1)^n amplitude of the breaker voltage after the chop, V (undamped " + std::to_string(undamped) +
             " V)",
         cda_amplitude, tol);
  report("none: the same, V (last 20 steps: " + std::to_string(trap_late) + " V)", trap_amplitude, tol);
  EXPECT_LT(cda_amplitude, tol);
  EXPECT_NEAR(trap_amplitude, undamped, 0.05 * undamped);
  EXPECT_GT(trap_late, 0.5 * undamped);  // sustained: still there 300 steps later
}

TEST(CriticalDamping, ChoppedInductorSettlesToTheOpenSteadyState) {
  const InductorChop cda(SwitchingDamping::critical_damping_adjustment);
  double v_err = 0.0, i_err = 0.0;
  for (std::size_t k = 0; k < cda.breaker_voltage_v.size(); ++k) {
    v_err = std::max(v_err, std::abs(cda.breaker_voltage_v[k] - cda.analytic_voltage_v[k]));
    i_err = std::max(i_err, std::abs(cda.inductor_current_a[k] - cda.analytic_current_a[k]));
  }
  // The chopped current leaves through the 1 MOhm within nanoseconds; what is left is
  // the damped residue (0.6 V, 0.6 uA through the 1 MOhm) and the trapezoidal warping
  // (w h)^2 / 12 of the open steady state. Tolerances: 1e-3 of the open current and of
  // the source peak.
  const double i_tol = 1e-3 * cda.open_peak_a;
  const double v_tol = 1e-3 * InductorChop::e_peak_v;
  report("CDA: inductor current vs open steady state, A (chopped " + std::to_string(cda.chopped_a) + " A)", i_err,
         i_tol);
  report("CDA: breaker voltage vs open steady state, V", v_err, v_tol);
  EXPECT_LT(i_err, i_tol);
  EXPECT_LT(v_err, v_tol);
}

}  // namespace
}  // namespace nmg::emt::test
