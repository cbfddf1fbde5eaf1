// The switching bridge applies exact volt-seconds in every EMT step, whatever the ratio
// of step and carrier period; the bridge branch integrates them exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "inverter_test_support.hpp"
#include "nmg/emt/basic_elements.hpp"
#include "nmg/inverter/bridge_branch.hpp"
#include "nmg/inverter/carrier_pwm.hpp"

namespace nmg::inverter::test {
namespace {

// Independent carrier: (2/pi) asin(cos(2 pi t / T)) is the same triangle (+1 at t = 0).
double triangle(double t, double period) { return 2.0 / kPi * std::asin(std::cos(2.0 * kPi * t / period)); }

// On-time of m > carrier in [t0, t1], from the crossing instants found by bisection on
// each monotonic half period.
double on_time_by_bisection(double m, double t0, double t1, double period) {
  double on = 0.0;
  const double half = 0.5 * period;
  for (double a = std::floor(t0 / half) * half; a < t1; a += half) {
    const double b = a + half;
    auto f = [&](double t) { return m - triangle(t, period); };  // > 0: leg on
    double lo = a, hi = b;
    const bool on_at_a = f(a + 1e-15 * period) > 0.0;
    for (int it = 0; it < 200 && hi - lo > 1e-18; ++it) {
      const double mid = 0.5 * (lo + hi);
      ((f(mid) > 0.0) == on_at_a ? lo : hi) = mid;
    }
    const double cross = ((f(b - 1e-15 * period) > 0.0) == on_at_a) ? b : 0.5 * (lo + hi);
    // On on [a, cross) if on_at_a, else on [cross, b).
    const double on_a = on_at_a ? a : cross, on_b = on_at_a ? cross : b;
    on += std::max(0.0, std::min(on_b, t1) - std::max(on_a, t0));
  }
  return on;
}

TEST(BridgeVoltSeconds, StepOnTimeEqualsCrossingInstantIntegralForStepsThatDoNotDivideThePeriod) {
  const TriangleCarrier carrier(10e3);
  const double step = 7e-6;  // 100 us / 7 us is not an integer
  double worst = 0.0;
  for (int n = 0; n < 2000; ++n) {
    const double m = 0.93 * std::sin(0.0137 * n + 0.4);  // a new modulation every step
    const double t0 = n * step, t1 = (n + 1) * step;
    const double exact = on_time_by_bisection(m, t0, t1, carrier.period_s());
    worst = std::max(worst, std::abs(carrier.on_fraction(m, t0, t1) * step - exact));
  }
  // Round-off of t / T at t ~ 14 ms and of the bisection (1e-18 s): far below 1e-15 s.
  EXPECT_LT(worst, 1e-15);
}

TEST(BridgeVoltSeconds, LegVoltageIntegralOverCarrierPeriodsIsDutyTimesVdcTimesPeriod) {
  InverterParams p;
  const double v_dc = p.v_dc_v;
  const TriangleCarrier carrier(p.pwm.carrier_hz);
  for (double step : {3e-6, 7e-6, 13e-6}) {  // none divides 100 us
    // k periods made of whole steps: k T = N h.
    const double periods = step * 1e6;  // 3, 7, 13 periods = 100 steps
    for (double m : {-0.95, -0.3, 0.0, 0.42, 0.999}) {
      double volt_seconds = 0.0;  // against the negative rail: leg at V_dc while on
      for (int n = 0; n < 100; ++n) volt_seconds += carrier.on_fraction(m, n * step, (n + 1) * step) * v_dc * step;
      const double duty = 0.5 * (1.0 + m);
      EXPECT_NEAR(volt_seconds, duty * v_dc * periods * carrier.period_s(), 1e-12 * v_dc * periods * carrier.period_s())
          << "step " << step << " m " << m;
    }
    // And over one period from an instant that is not on a step boundary.
    EXPECT_NEAR(carrier.on_fraction(0.3, 37e-6, 137e-6), 0.65, 1e-12);
  }
}

TEST(BridgeVoltSeconds, InductorCurrentIsExactIntegralOfSwitchedWaveformAtEveryStep) {
  // Bridge + pure L_f into a resistor: L i(N) = integral of e - trapezoidal integral of
  // the node voltage. The e part must be exact (bisection crossings), the v part is the
  // trapezoidal rule the engine uses for everything else.
  constexpr double l_h = 50e-6, r_load = 0.2, step = 7e-6, v_dc = 850.0;
  emt::Circuit c;
  const emt::Nodes<3> n = c.add_three_phase_bus("f");
  auto& bridge = c.add<BridgeBranch>("bridge", n, 0.0, l_h, step);
  for (std::size_t k = 0; k < 3; ++k) c.add<emt::Resistor>("r" + std::to_string(k), n[k], emt::kGround, r_load);
  emt::Simulation sim(std::move(c), {step});
  const TriangleCarrier carrier(10e3);
  emt::Vec<3> e_integral = emt::Vec<3>::Zero(), v_integral = emt::Vec<3>::Zero(), v_prev = emt::Vec<3>::Zero();
  double worst = 0.0;
  for (int s = 0; s < 3000; ++s) {
    const double t0 = s * step, t1 = (s + 1) * step;
    emt::Vec<3> e;
    for (int k = 0; k < 3; ++k) {
      const double m = 0.9 * std::cos(2.0 * kPi * 60.0 * t0 - 2.0 * kPi * k / 3.0);
      e[k] = (2.0 * carrier.on_fraction(m, t0, t1) - 1.0) * 0.5 * v_dc;
      e_integral[k] += (2.0 * on_time_by_bisection(m, t0, t1, carrier.period_s()) - step) * 0.5 * v_dc;
    }
    bridge.set_step_average_voltage(e);
    sim.step();
    const emt::Vec<3> v = node_voltages(sim, n);
    v_integral += 0.5 * step * (v + v_prev);
    v_prev = v;
    const emt::Vec<3> expected = (e_integral - v_integral) / l_h;
    worst = std::max(worst, (bridge.current_a() - expected).cwiseAbs().maxCoeff());
  }
  // Currents of ~1e3 A accumulated over 3000 steps: round-off ~1e-9 A.
  EXPECT_LT(worst, 1e-7);
}

}  // namespace
}  // namespace nmg::inverter::test
