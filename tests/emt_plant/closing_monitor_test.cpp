// The closing monitor alone: its one-cycle DFT against synthetic sinusoids of known angle,
// amplitude and frequency, and the whole record against a small circuit with an analytic
// answer: two three-phase sources behind R-L tied by a breaker.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>
#include <vector>

#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/phasor.hpp"
#include "nmg/emt/stamp.hpp"
#include "nmg/emt_plant/closing_monitor.hpp"

namespace nmg::emt_plant::test {
namespace {

using C = std::complex<double>;
constexpr double kPi = std::numbers::pi;
constexpr double kF = 60.0;
constexpr double kOmega = 2.0 * kPi * kF;
constexpr double kDeg = 180.0 / kPi;

void report(const std::string& what, double measured, double tolerance) {
  std::cout << "[ measured ] " << what << ": " << measured << " (tolerance " << tolerance << ")\n";
}

std::vector<double> cosine(int n, double t0_s, double h_s, double amplitude, double omega, double phase_rad) {
  std::vector<double> x(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) x[static_cast<std::size_t>(k)] = amplitude * std::cos(omega * (t0_s + k * h_s) + phase_rad);
  return x;
}

// The image term's modulus for a cosine at omega_x analysed at kOmega:
// |(1/N) sum_k exp(-j (kOmega + omega_x) t_k)| = |sin(N theta / 2) / (N sin(theta / 2))|.
double image_bound(int n, double h_s, double omega_x) {
  const double theta = (kOmega + omega_x) * h_s;
  return std::abs(std::sin(n * theta / 2.0) / (n * std::sin(theta / 2.0)));
}

// A DFT over N = round(T/h) samples is exact up to the image term of the negative-frequency
// half of the cosine, whose modulus the closed form bounds; the bound is also nearly reached
// (the error is the image term, nothing else), so the test sees the rounding, not noise.
TEST(ClosingPhasor, OneCycleDftErrorIsTheImageTermOfTheRoundedWindow) {
  for (const std::int64_t step_ns : {20'000, 5'000, 7'000}) {  // 833.33, 3333.33, 2380.95 per cycle
    const double h_s = static_cast<double>(step_ns) * 1e-9;
    const int n = samples_per_cycle(step_ns, kF);
    EXPECT_EQ(n, std::lround(1.0 / (kF * h_s)));
    const double bound = window_phasor_error_bound(n, kOmega * h_s);
    EXPECT_NEAR(bound, image_bound(n, h_s, kOmega), 1e-15);
    // About |1 - N h / T|.
    EXPECT_NEAR(bound, std::abs(1.0 - n * h_s * kF), 0.05 * std::abs(1.0 - n * h_s * kF));
    double worst = 0.0, worst_angle_deg = 0.0;
    constexpr double kAmplitude = 3396.6;  // 4.16 kV line-to-line, peak phase
    for (double phase_deg = -179.0; phase_deg <= 180.0; phase_deg += 7.0) {
      const double t0_s = 12.345678;  // any instant: the reference is omega t
      const C x = window_phasor(cosine(n, t0_s, h_s, kAmplitude, kOmega, phase_deg / kDeg),
                                std::remainder(kOmega * t0_s, 2.0 * kPi), kOmega * h_s);
      const C want = std::polar(kAmplitude, phase_deg / kDeg);
      worst = std::max(worst, std::abs(x - want) / kAmplitude);
      worst_angle_deg = std::max(worst_angle_deg, std::abs(std::arg(x / want)) * kDeg);
    }
    report("step " + std::to_string(step_ns) + " ns, N " + std::to_string(n) + ": relative phasor error", worst, bound);
    report("  angle error deg", worst_angle_deg, std::asin(bound) * kDeg);
    EXPECT_LE(worst, bound * (1.0 + 1e-9) + 1e-12);
    EXPECT_GT(worst, 0.5 * bound);
  }
  // A whole number of cycles (50 Hz at 20 us: 1000 samples): exact, as emt::fundamental_phasor.
  const double w50 = 2.0 * kPi * 50.0;
  const std::vector<double> x = cosine(1000, 0.37, 20e-6, 100.0, w50, 0.3);
  const C got = window_phasor(x, w50 * 0.37, w50 * 20e-6);
  EXPECT_LT(std::abs(got - emt::fundamental_phasor(x, 0.37, 20e-6, 50.0)), 1e-9);
  EXPECT_LT(std::abs(got - std::polar(100.0, 0.3)), 1e-9);
}

// Two consecutive windows of a cosine at 60 Hz + df: the main term rotates by exactly
// 2 pi df N h between them, so the phase advance over N h seconds gives df up to the two
// windows' image terms: |error| <= 2 asin(b) / (2 pi N h).
TEST(ClosingPhasor, PhaseAdvanceOverOneCycleIsTheFrequencyOffset) {
  constexpr std::int64_t step_ns = 20'000;
  const double h_s = static_cast<double>(step_ns) * 1e-9;
  const int n = samples_per_cycle(step_ns, kF);
  for (const double df_hz : {-0.5, -0.05, 0.1, 0.3}) {
    const double w = kOmega + 2.0 * kPi * df_hz;
    const std::vector<double> x = cosine(2 * n, 3.0, h_s, 100.0, w, 1.0);
    const C first = window_phasor(std::span(x).first(static_cast<std::size_t>(n)), kOmega * 3.0, kOmega * h_s);
    const C second = window_phasor(std::span(x).last(static_cast<std::size_t>(n)), kOmega * (3.0 + n * h_s),
                                   kOmega * h_s);
    const double got_hz = std::arg(second * std::conj(first)) / (2.0 * kPi * n * h_s);
    const double tol = 2.0 * std::asin(image_bound(n, h_s, w)) / (2.0 * kPi * n * h_s);
    report("df " + std::to_string(df_hz) + " Hz: error Hz", got_hz - df_hz, tol);
    EXPECT_NEAR(got_hz, df_hz, tol);
  }
}

// Source a (4.16 kV, 0 deg, 60 Hz) - R - L - node a | breaker | node b - L - R - source b.
// Open, the 1 MOhm of the breaker carries ~3 mA: the nodes are the sources to 2e-6.
constexpr double kR_ohm = 0.5, kL_h = 5e-3, kVll = 4160.0;
constexpr std::int64_t kStep_ns = 20'000;
constexpr double kH_s = 20e-6;
const double kNominalPeak_v = kVll / std::sqrt(3.0) * std::numbers::sqrt2;

struct TwoSources {
  C e_a = 0.0, e_b = 0.0;  // phase a phasors (b and c: -120, +120 deg)
  double p_w = 0.0;        // a stand-in meter the test drives
  emt::Breaker<3>* breaker = nullptr;
  std::unique_ptr<emt::Simulation> sim;
  std::unique_ptr<ClosingMonitor> monitor;

  TwoSources(double angle_b_rad, double magnitude_b_pu, double f_b_hz) {
    emt::Circuit c;
    const emt::Nodes<3> sa = c.add_three_phase_bus("sa"), ma = c.add_three_phase_bus("ma"),
                        a = c.add_three_phase_bus("a"), b = c.add_three_phase_bus("b"),
                        mb = c.add_three_phase_bus("mb"), sb = c.add_three_phase_bus("sb");
    const emt::CVec<3> ea = emt::balanced_phasors(kVll, 0.0), eb = emt::balanced_phasors(kVll * magnitude_b_pu, angle_b_rad);
    e_a = ea[0];
    e_b = eb[0];
    c.add<emt::SinusoidalVoltageSource<3>>("ea", sa, emt::ground_nodes<3>(), ea, kF);
    c.add<emt::SinusoidalVoltageSource<3>>("eb", sb, emt::ground_nodes<3>(), eb, f_b_hz);
    for (std::size_t p = 0; p < 3; ++p) {
      const std::string ph = std::to_string(p + 1);
      c.add<emt::Resistor>("ra" + ph, sa[p], ma[p], kR_ohm);
      c.add<emt::Inductor>("la" + ph, ma[p], a[p], kL_h);
      c.add<emt::Resistor>("rb" + ph, sb[p], mb[p], kR_ohm);
      c.add<emt::Inductor>("lb" + ph, mb[p], b[p], kL_h);
    }
    breaker = &c.add<emt::Breaker<3>>("brk", a, b, false);
    BreakerPoles poles{.breaker_id = 4,
                       .phase = {1, 2, 3},
                       .side_a = {a.begin(), a.end()},
                       .side_b = {b.begin(), b.end()},
                       .nominal_peak_v = {kNominalPeak_v, kNominalPeak_v, kNominalPeak_v},
                       .pole_current_a = breaker->current_a().data()};
    sim = std::make_unique<emt::Simulation>(std::move(c), emt::SimulationOptions{.step_s = kH_s});
    sim->initialize_zero_state();
    monitor = std::make_unique<ClosingMonitor>(std::vector{poles}, std::vector<PowerMeter>{{7, &p_w}}, kStep_ns, kF);
  }
  // The stand-in P: 1 kW at 7 Hz.
  static double p_at(double t_s) { return 1e3 * std::sin(2.0 * kPi * 7.0 * t_s); }
  void step() {
    sim->step();
    p_w = p_at(sim->time_s());
    monitor->after_step(*sim);
  }
  void run(double seconds) {
    for (long k = std::lround(seconds / kH_s); k > 0; --k) step();
  }
  void set_breaker(bool closed) {
    monitor->breaker_changed(0, closed, sim->step_index());
    sim->set_switch(*breaker, closed);
  }
};

// The analytic closing current of phase p (emt tests' BreakerClosing): steady state through
// Z = 2 (R + j w L) + R_closed plus the offset that makes it continuous at t* = t_n, from
// the open current (E_a - E_b) / (Z_open). t_n: the simulation's default critical damping
// adjustment integrates the closed circuit over the whole closing step (the trapezoidal
// rule alone would place the closing at t_n + h/2).
double analytic_current(const TwoSources& s, int p, double t_close_s, double t_s) {
  const C rot = std::polar(1.0, -2.0 * kPi / 3.0 * p);
  const C de = (s.e_a - s.e_b) * rot;
  const emt::BreakerParameters bp{};
  const C z = 2.0 * C(kR_ohm, kOmega * kL_h) + bp.closed_r_ohm, z_open = z - bp.closed_r_ohm + bp.open_r_ohm;
  const double tau_s = 2.0 * kL_h / (2.0 * kR_ohm + bp.closed_r_ohm);
  const double t_star = t_close_s;
  const auto ss = [&](double t) { return (de / z * std::polar(1.0, kOmega * t)).real(); };
  const double i0 = (de / z_open * std::polar(1.0, kOmega * t_star)).real();
  return ss(t_s) + (i0 - ss(t_star)) * std::exp(-(t_s - t_star) / tau_s);
}

struct Expected {
  double peak_a = 0.0, settled_a = 0.0, p_swing_w = 0.0;
};
Expected expected_window(const TwoSources& s, double t_close_s, std::int64_t window_steps, int cycle) {
  Expected e;
  for (std::int64_t k = 1; k <= window_steps; ++k) {
    const double t = t_close_s + static_cast<double>(k) * kH_s;
    for (int p = 0; p < 3; ++p) {
      const double i = std::abs(analytic_current(s, p, t_close_s, t));
      e.peak_a = std::max(e.peak_a, i);
      if (k > window_steps - cycle) e.settled_a = std::max(e.settled_a, i);
    }
    e.p_swing_w = std::max(e.p_swing_w, std::abs(TwoSources::p_at(t) - TwoSources::p_at(t_close_s)));
  }
  return e;
}

// Closing at a known angle: the record's angle and voltage difference are the sources' to
// the DFT's image bound (two sides), and its peak and settled currents the analytic inrush.
TEST(ClosingMonitor, RecordsTheSourceAngleAndTheAnalyticInrushOfTwoSources) {
  double peak_at_0 = 0.0, peak_at_60 = 0.0;
  for (const double angle_deg : {0.0, 60.0, -150.0}) {
    TwoSources s(-angle_deg / kDeg, angle_deg == 0.0 ? 1.0 : 0.95, kF);  // side a leads b by angle_deg
    s.run(0.1);
    const double t_close = s.sim->time_s();
    s.set_breaker(true);
    s.run(0.1);
    const std::vector<sim::ClosingMeasurement> got = s.monitor->take(false);
    ASSERT_EQ(got.size(), 1u);
    const sim::ClosingMeasurement& r = got[0];
    EXPECT_EQ(r.breaker_id, 4);
    EXPECT_EQ(r.close_time_ns, std::llround(t_close * 1e9));
    EXPECT_EQ(r.window_ns, sim::kClosingWindowNs);

    const double b = window_phasor_error_bound(s.monitor->cycle_samples(), kOmega * kH_s);
    const double angle_tol_deg = 2.0 * std::asin(b) * kDeg + 1e-3;  // + the ~3 mA leak's 2e-6 rad
    const double v_tol_pct = 2.0 * b * 100.0 + 1e-3;
    const double want_v_pct = (std::abs(s.e_a) - std::abs(s.e_b)) / kNominalPeak_v * 100.0;
    for (int p = 0; p < 3; ++p) {
      report("closing at " + std::to_string(angle_deg) + " deg, pole " + std::to_string(p) + ": angle error deg",
             r.angle_diff_deg[static_cast<std::size_t>(p)] - angle_deg, angle_tol_deg);
      EXPECT_NEAR(r.angle_diff_deg[static_cast<std::size_t>(p)], angle_deg, angle_tol_deg);
      EXPECT_NEAR(r.voltage_diff_pct[static_cast<std::size_t>(p)], want_v_pct, v_tol_pct);
    }
    // Balanced abc sources: the positive sequence is each pole's phasor (a wrong rotation
    // would give the negative sequence, zero here).
    EXPECT_NEAR(r.angle_pos_seq_deg, angle_deg, angle_tol_deg);
    EXPECT_NEAR(r.voltage_diff_pos_seq_pct, want_v_pct, v_tol_pct);
    EXPECT_NEAR(r.slip_hz, 0.0, 1e-3);

    const Expected want = expected_window(s, t_close, s.monitor->window_steps(), s.monitor->cycle_samples());
    // The emt tests' bound on the inrush (closing step's error of order h^2, warping
    // (wh)^2/12), ten times, plus 0.01 A for the open breaker's leak.
    const double tau_s = kL_h / kR_ohm;
    const double i_tol = 10.0 * want.peak_a * (std::pow(kOmega * kH_s, 2) / 12.0 + std::pow(kH_s / tau_s, 2)) + 0.01;
    report("  peak current A (analytic " + std::to_string(want.peak_a) + ")", r.peak_current_a - want.peak_a, i_tol);
    EXPECT_NEAR(r.peak_current_a, want.peak_a, i_tol);
    EXPECT_NEAR(r.settled_current_a, want.settled_a, i_tol);
    ASSERT_EQ(r.p_swing_w.size(), 1u);
    EXPECT_EQ(r.p_swing_w[0].first, 7);
    EXPECT_NEAR(r.p_swing_w[0].second, want.p_swing_w, 1e-9);
    if (angle_deg == 0.0) peak_at_0 = r.peak_current_a;
    if (angle_deg == 60.0) peak_at_60 = r.peak_current_a;
  }
  // In phase and at equal voltage nothing but the leak flows; at 60 deg, 0.95 pu, about 1 pu / |Z|.
  EXPECT_LT(peak_at_0, 0.1);
  EXPECT_GT(peak_at_60, 1000.0);
}

// Source b at 60.25 Hz: side a falls behind b by 0.25 Hz.
TEST(ClosingMonitor, SlipIsTheFrequencyDifferenceOfTheSides) {
  TwoSources s(0.0, 1.0, kF + 0.25);
  s.run(0.2);
  s.set_breaker(true);
  s.run(0.1);
  const std::vector<sim::ClosingMeasurement> got = s.monitor->take(false);
  ASSERT_EQ(got.size(), 1u);
  const int n = s.monitor->cycle_samples();
  const double tol = (2.0 * std::asin(image_bound(n, kH_s, kOmega)) +
                      2.0 * std::asin(image_bound(n, kH_s, kOmega + 2.0 * kPi * 0.25))) /
                     (2.0 * kPi * n * kH_s);
  report("slip error Hz", got[0].slip_hz + 0.25, tol);
  EXPECT_NEAR(got[0].slip_hz, -0.25, tol);
}

// Handed out once: not before its window has run, then not again; a reopening ends the
// window (no settled current: its last cycle never came); run_ending cuts a running one.
TEST(ClosingMonitor, RecordIsHandedOutOnceAfterItsWindowOrWhenCut) {
  TwoSources s(-0.5, 1.0, kF);
  s.set_breaker(true);  // at t = 0: no cycle before it
  s.run(0.05);
  EXPECT_TRUE(s.monitor->take(false).empty());
  s.run(0.05);
  std::vector<sim::ClosingMeasurement> got = s.monitor->take(false);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_TRUE(std::isnan(got[0].angle_diff_deg[0]));
  EXPECT_TRUE(std::isnan(got[0].slip_hz));
  EXPECT_GT(got[0].peak_current_a, 100.0);
  EXPECT_TRUE(s.monitor->take(true).empty());

  s.set_breaker(false);
  s.run(0.05);
  s.set_breaker(true);  // window 2, reopened after 30 ms
  s.run(0.03);
  s.set_breaker(false);
  s.run(0.05);
  s.set_breaker(true);  // window 3, held until the run ends at 20 ms
  s.run(0.02);
  EXPECT_EQ(s.monitor->take(false).size(), 1u);  // window 2 only
  got = s.monitor->take(true);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].window_ns, 20 * kNsPerMilli);
  EXPECT_TRUE(std::isnan(got[0].settled_current_a));
  // Its angle is not checked: 50 ms after an interruption the open side still carries what
  // the interruption left (measured 0.12 deg off the sources' 28.6).
  EXPECT_FALSE(std::isnan(got[0].angle_diff_deg[0]));
}

// A window reused before take(): the earlier record is kept, in closing order.
TEST(ClosingMonitor, ReclosingBeforeTakeKeepsBothRecords) {
  TwoSources s(0.2, 1.0, kF);
  s.run(0.04);
  s.set_breaker(true);
  s.run(0.01);
  s.set_breaker(false);
  s.run(0.04);
  s.set_breaker(true);
  s.run(0.1);
  const std::vector<sim::ClosingMeasurement> got = s.monitor->take(false);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].close_time_ns, 40 * kNsPerMilli);
  EXPECT_EQ(got[0].window_ns, 10 * kNsPerMilli);
  EXPECT_EQ(got[1].close_time_ns, 90 * kNsPerMilli);
  EXPECT_EQ(got[1].window_ns, sim::kClosingWindowNs);
}

}  // namespace
}  // namespace nmg::emt_plant::test
