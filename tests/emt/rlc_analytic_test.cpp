// RL, RC and RLC circuits against their analytic solutions.
#include <gtest/gtest.h>

#include <cmath>

#include "emt_test_support.hpp"
#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/controlled_source.hpp"

namespace nmg::emt::test {
namespace {

constexpr double kE_v = 100.0;
constexpr double kR_ohm = 1.0;
constexpr double kL_h = 10e-3;  // tau = L/R = 10 ms
constexpr double kC_f = 1e-3;   // tau = RC = 1 ms
constexpr double kH_s = 20e-6;

struct Series {
  Circuit circuit;
  NodeIndex src, mid;
  ControlledSource<1>* dc = nullptr;
};

// Source e at node src, R from src to mid, then `load` from mid to ground.
Series make_series(bool sinusoidal) {
  Series s;
  s.src = s.circuit.add_node("src");
  s.mid = s.circuit.add_node("mid");
  if (sinusoidal) {
    // e(t) = E sin(w t) = Re(-jE exp(jwt)): zero at t = 0, consistent with a zero state.
    s.circuit.add<SinusoidalVoltageSource<1>>("e", Nodes<1>{s.src}, Nodes<1>{kGround},
                                              CVec<1>(std::complex<double>(0.0, -kE_v)), kF60);
  } else {
    s.dc = &s.circuit.add<ControlledSource<1>>("e", SourceKind::voltage, Nodes<1>{s.src}, Nodes<1>{kGround});
    s.dc->set_value(Vec<1>::Constant(kE_v));
  }
  s.circuit.add<Resistor>("r", s.src, s.mid, kR_ohm);
  return s;
}

double max_abs_error(const std::vector<double>& got, double h, auto&& analytic) {
  double err = 0.0;
  for (std::size_t k = 0; k < got.size(); ++k) {
    err = std::max(err, std::abs(got[k] - analytic(static_cast<double>(k + 1) * h)));
  }
  return err;
}

// A step at t = 0 from a zero state: the trapezoidal rule integrates the jump as a ramp
// over the first step, which is the exact response to a step at h/2 up to O((h/tau)^2)
// (the first sample is off by (E/R)(h/tau)^2/8). Tolerance: 20 times that.
TEST(RlcAnalytic, RlStepResponseIsExponentialRiseDelayedByHalfStep) {
  Series s = make_series(false);
  auto& l = s.circuit.add<Inductor>("l", s.mid, kGround, kL_h);
  Simulation sim(std::move(s.circuit), {kH_s});
  const double tau = kL_h / kR_ohm;
  const auto i = record(sim, 5000, [&](const Simulation&) { return l.current_a(); });
  const double err = max_abs_error(i, kH_s, [&](double t) { return kE_v / kR_ohm * (1.0 - std::exp(-(t - kH_s / 2) / tau)); });
  const double bound = kE_v / kR_ohm * std::pow(kH_s / tau, 2) / 8.0;
  report("RL step max error A", err, 20.0 * bound);
  EXPECT_LT(err, 20.0 * bound);
}

TEST(RlcAnalytic, RcStepResponseIsExponentialChargeDelayedByHalfStep) {
  Series s = make_series(false);
  auto& c = s.circuit.add<Capacitor>("c", s.mid, kGround, kC_f);
  Simulation sim(std::move(s.circuit), {kH_s});
  const double tau = kR_ohm * kC_f;
  const auto v = record(sim, 500, [&](const Simulation&) { return c.voltage_v(); });
  const double err = max_abs_error(v, kH_s, [&](double t) { return kE_v * (1.0 - std::exp(-(t - kH_s / 2) / tau)); });
  const double bound = kE_v * std::pow(kH_s / tau, 2) / 8.0;
  report("RC step max error V", err, 20.0 * bound);
  EXPECT_LT(err, 20.0 * bound);
}

// e = E sin(wt) from rest: i = |I| [sin(wt - theta) + sin(theta) exp(-t/tau)].
// Tolerance: 10 times the trapezoidal error (wh)^2/12 of the steady-state amplitude.
TEST(RlcAnalytic, RlSinusoidalResponseIsSteadyStatePlusDecayingDcOffset) {
  Series s = make_series(true);
  auto& l = s.circuit.add<Inductor>("l", s.mid, kGround, kL_h);
  Simulation sim(std::move(s.circuit), {kH_s});
  const double z = std::hypot(kR_ohm, kW60 * kL_h);
  const double theta = std::atan2(kW60 * kL_h, kR_ohm);
  const double tau = kL_h / kR_ohm;
  const double amplitude = kE_v / z;
  const auto i = record(sim, 5000, [&](const Simulation&) { return l.current_a(); });
  const double err = max_abs_error(i, kH_s, [&](double t) {
    return amplitude * (std::sin(kW60 * t - theta) + std::sin(theta) * std::exp(-t / tau));
  });
  const double tol = 10.0 * amplitude * trapezoidal_relative_error(kW60 * kH_s);
  report("RL sine max error A", err, tol);
  EXPECT_LT(err, tol);
}

// Series RLC from rest, underdamped: i = i_ss + exp(-alpha t)(A cos wd t + B sin wd t),
// with A, B from i(0) = 0 and L di/dt(0) = e(0) - R i(0) - v_C(0) = 0.
TEST(RlcAnalytic, SeriesRlcSinusoidalResponseMatchesClosedForm) {
  constexpr double c_f = 200e-6;  // f0 = 113 Hz, alpha = 50 1/s: underdamped
  Series s = make_series(true);
  const NodeIndex between = s.circuit.add_node("lc");
  auto& l = s.circuit.add<Inductor>("l", s.mid, between, kL_h);
  s.circuit.add<Capacitor>("c", between, kGround, c_f);
  Simulation sim(std::move(s.circuit), {kH_s});

  using C = std::complex<double>;
  const C z = kR_ohm + C(0, kW60 * kL_h) + 1.0 / C(0, kW60 * c_f);
  const C i_ph = C(0, -kE_v) / z;
  const double alpha = kR_ohm / (2 * kL_h);
  const double wd = std::sqrt(1.0 / (kL_h * c_f) - alpha * alpha);
  const double a = -i_ph.real();
  const double b = (alpha * a - (C(0, kW60) * i_ph).real()) / wd;
  const auto i = record(sim, 10000, [&](const Simulation&) { return l.current_a(); });
  const double err = max_abs_error(i, kH_s, [&](double t) {
    return (i_ph * std::polar(1.0, kW60 * t)).real() + std::exp(-alpha * t) * (a * std::cos(wd * t) + b * std::sin(wd * t));
  });
  // The fastest mode is the natural one at wd > w: bound its error, with the peak current.
  const double peak = std::abs(i_ph) + std::hypot(a, b);
  const double tol = 10.0 * peak * trapezoidal_relative_error(wd * kH_s);
  report("RLC sine max error A", err, tol);
  EXPECT_LT(err, tol);
}

// Started from the phasor solution, the RLC stays in sinusoidal steady state: no
// transient beyond the trapezoidal frequency warping.
TEST(RlcAnalytic, PhasorInitializedRlcStartsInSteadyState) {
  constexpr double c_f = 200e-6;
  Series s = make_series(true);
  const NodeIndex between = s.circuit.add_node("lc");
  auto& l = s.circuit.add<Inductor>("l", s.mid, between, kL_h);
  s.circuit.add<Capacitor>("c", between, kGround, c_f);
  Simulation sim(std::move(s.circuit), {kH_s});

  using C = std::complex<double>;
  const C e = C(0, -kE_v);
  const C z_c = 1.0 / C(0, kW60 * c_f);
  const C i_ph = e / (kR_ohm + C(0, kW60 * kL_h) + z_c);
  const std::vector<C> v0 = {e, e - kR_ohm * i_ph, i_ph * z_c};  // src, mid, lc
  sim.initialize_from_phasors(v0, kF60);
  const auto i = record(sim, 5000, [&](const Simulation&) { return l.current_a(); });
  const double err = max_abs_error(i, kH_s, [&](double t) { return (i_ph * std::polar(1.0, kW60 * t)).real(); });
  const double wd = std::sqrt(1.0 / (kL_h * c_f));
  const double tol = 10.0 * std::abs(i_ph) * trapezoidal_relative_error(wd * kH_s);
  report("RLC from phasors max error A", err, tol);
  EXPECT_LT(err, tol);
  // From rest the same circuit has a transient of the order of the steady state itself.
  EXPECT_LT(err, 1e-3 * std::abs(i_ph));
}

}  // namespace
}  // namespace nmg::emt::test
