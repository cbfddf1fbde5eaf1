// Shorts (short_circuit.hpp) on a circuit with an answer by hand: a three-phase ideal
// source behind a resistor per phase feeding a bus. Resistive only, so the fault current
// has no transient: it is Ohm's law from the step the short closes to the step it opens.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "nmg/emt/simulation.hpp"
#include "nmg/emt_plant/closing_monitor.hpp"
#include "nmg/emt_plant/short_circuit.hpp"
#include "nmg/emt_plant/short_circuit_monitor.hpp"
#include "nmg/feeder/assembled_circuit.hpp"

namespace nmg::emt_plant::test {
namespace {

constexpr double kPeakV = 3396.6;  // 4.16 kV line-to-line, peak phase
constexpr double kSourceOhm = 2.0;
constexpr std::int64_t kStepNs = 20'000;
constexpr double kOmega = 2.0 * std::numbers::pi * 60.0;

// Source (internal nodes) - kSourceOhm per phase - bus "f" (a, b, c), nothing else: no load.
feeder::CircuitDescription source_and_bus() {
  feeder::CircuitDescription d;
  Eigen::VectorXcd e(3);
  std::vector<emt::NodeIndex> src, bus;
  for (int p = 1; p <= 3; ++p) {
    src.push_back(d.add_node({"src", p, 0.0}));
    bus.push_back(d.add_node({"f", p, 2401.8}));
    e(p - 1) = std::polar(kPeakV, -2.0 * std::numbers::pi / 3.0 * (p - 1));
  }
  d.sources.push_back({"vsource.src", src, {emt::kGround, emt::kGround, emt::kGround}, e});
  for (int p = 0; p < 3; ++p)
    d.resistors.push_back({"rs" + std::to_string(p), src[static_cast<std::size_t>(p)], bus[static_cast<std::size_t>(p)], kSourceOhm});
  return d;
}

double source_v(int phase, double t_s) { return kPeakV * std::cos(kOmega * t_s - 2.0 * std::numbers::pi / 3.0 * phase); }

struct FaultRun {
  std::array<double, 3> worst_error_a{};  // against the hand answer, while active
  std::array<double, 3> worst_idle_a{};   // |i| while not active
  int active_steps = 0;
  sim::ShortMeasurement measured;  // by the monitor (no inverters here)
};

// Steps 0.05 s with one short from on_ns to off_ns; `want(phase, t)` is the hand answer.
template <class Want>
FaultRun run_short(const ShortCircuit& s, Want want) {
  feeder::AssembledCircuit c = feeder::build_emt_circuit(source_and_bus());
  ShortCircuits shorts(c, {s}, {}, kStepNs);
  ShortCircuitMonitor monitor(shorts, {}, samples_per_cycle(kStepNs, 60.0));
  emt::Simulation sim(std::move(c.circuit), {.step_s = kStepNs * 1e-9});
  sim.initialize_zero_state();
  FaultRun r;
  for (int k = 0; k < 2500; ++k) {
    shorts.apply_due(sim);
    sim.step();
    const double t_s = sim.time_s();
    const std::array<double, 3> i = shorts.current_a(0);
    for (int p = 0; p < 3; ++p) {
      const auto ph = static_cast<std::size_t>(p);
      if (shorts.active(0)) r.worst_error_a[ph] = std::max(r.worst_error_a[ph], std::abs(i[ph] - want(p, t_s)));
      else r.worst_idle_a[ph] = std::max(r.worst_idle_a[ph], std::abs(i[ph]));
    }
    r.active_steps += shorts.active(0) ? 1 : 0;
    monitor.after_step();
  }
  r.measured = monitor.measurement(0);
  return r;
}

ShortCircuit short_at_f(std::array<bool, 3> phases, bool grounded, double r_ohm, double r_ground_ohm) {
  return {.bus = "f", .phases = phases, .grounded = grounded, .r_ohm = r_ohm, .r_ground_ohm = r_ground_ohm,
          .on_ns = 10'010'000, .off_ns = 30'000'000};  // on between steps: the next one
}

TEST(ShortCircuit, SingleLineToGroundCarriesTheSourceVoltageOverTheLoopResistance) {
  const double r = 0.5, rg = 1.5;
  const FaultRun run = run_short(short_at_f({true, false, false}, true, r, rg),
                            [&](int p, double t) { return p == 0 ? source_v(0, t) / (kSourceOhm + r + rg) : 0.0; });
  // Active from the first step at or after 10.01 ms (step 501) to the one at 30 ms (1500).
  EXPECT_EQ(run.active_steps, 1500 - 501);
  // The open paths leak through 1 MOhm: mA. Peak fault current: 3396.6 / 4 = 849 A.
  EXPECT_LT(run.worst_error_a[0], 1e-2);
  EXPECT_LT(run.worst_idle_a[0], 1e-2);
  // The monitor: the peak and the last cycle's RMS of E / 4 ohm (833 samples: 0.04 % short
  // of a cycle, so the RMS is exact to about that).
  const double peak = kPeakV / (kSourceOhm + r + rg);
  EXPECT_NEAR(run.measured.peak_current_a[0], peak, 1e-3 * peak);
  EXPECT_NEAR(run.measured.rms_current_a[0], peak / std::sqrt(2.0), 1e-3 * peak);
  EXPECT_TRUE(std::isnan(run.measured.peak_current_a[1]));  // phase b not faulted
  EXPECT_TRUE(std::isnan(run.measured.ibr_rms_current_pu));  // no inverters
}

TEST(ShortCircuit, LineToLineCarriesTheDifferenceOverBothPaths) {
  const double r = 0.25;
  const auto want = [&](int p, double t) {
    const double i_b = (source_v(1, t) - source_v(2, t)) / (2.0 * kSourceOhm + 2.0 * r);
    return p == 1 ? i_b : p == 2 ? -i_b : 0.0;
  };
  const FaultRun run = run_short(short_at_f({false, true, true}, false, r, 0.0), want);
  EXPECT_LT(run.worst_error_a[1], 1e-2);
  EXPECT_LT(run.worst_error_a[2], 1e-2);
}

TEST(ShortCircuit, BoltedThreePhaseIsTheBreakersClosedResistance) {
  // Bolted (r = 0): each path is kBoltedFaultOhm; the fault point of a balanced ungrounded
  // short stays at 0 V, so each phase carries V / (R_s + 1 mOhm).
  const FaultRun run = run_short(short_at_f({true, true, true}, false, 0.0, 0.0),
                            [](int p, double t) { return source_v(p, t) / (kSourceOhm + kBoltedFaultOhm); });
  for (double e : run.worst_error_a) EXPECT_LT(e, 1e-2);
}

// The DC offset: an SLG closing at a known point on the wave behind a series R-L. The current
// is the steady state plus the offset that makes it start from zero, decaying with tau = L/R:
//   i(t) = Re(I e^{j w t}) - Re(I e^{j w t*}) e^{-(t - t*)/tau},  I = E / (R + j w L),
// with t* the start of the closing step: the critical damping adjustment's two backward-Euler
// half steps put the switching there (the trapezoidal rule alone would put it half a step
// later; docs/emt.md, "Switching events").
TEST(ShortCircuit, DcOffsetOfAFaultAtAKnownPointOnTheWaveIsTheRlTransient) {
  constexpr double kR = 0.4, kL = 8e-3;  // X/R = 7.5: tau = 20 ms, a large offset
  feeder::CircuitDescription d = source_and_bus();
  d.resistors.clear();
  std::vector<emt::NodeIndex> src, bus;
  for (int p = 1; p <= 3; ++p) {
    src.push_back(d.node("src", p));
    bus.push_back(d.node("f", p));
  }
  d.lines.push_back({"rl", src, bus, Eigen::MatrixXd::Identity(3, 3) * kR, Eigen::MatrixXd::Identity(3, 3) * kL,
                     Eigen::MatrixXd::Zero(3, 3)});
  feeder::AssembledCircuit c = feeder::build_emt_circuit(std::move(d));
  // Phase a closes at its voltage zero crossing going up (cos(w t) = 0 at t = 3T/4 + kT):
  // the worst case for the offset of an inductive circuit. 12.5 ms is 625 steps.
  const ShortCircuit s{.bus = "f", .phases = {true, false, false}, .grounded = true, .r_ohm = 0.0,
                       .r_ground_ohm = 0.0, .on_ns = 12'500'000, .off_ns = 200'000'000};
  ShortCircuits shorts(c, {s}, {}, kStepNs);
  emt::Simulation sim(std::move(c.circuit), {.step_s = kStepNs * 1e-9});
  sim.initialize_zero_state();
  const double r_loop = kR + 2.0 * kBoltedFaultOhm, tau_s = kL / r_loop;
  const std::complex<double> i_phasor = kPeakV / std::complex<double>(r_loop, kOmega * kL);
  const double t_star = 12.5e-3;
  const auto want = [&](double t) {
    return (i_phasor * std::polar(1.0, kOmega * t)).real() -
           (i_phasor * std::polar(1.0, kOmega * t_star)).real() * std::exp(-(t - t_star) / tau_s);
  };
  double worst = 0.0, largest = 0.0;
  for (int k = 0; k < 5000; ++k) {  // 0.1 s: five tau
    shorts.apply_due(sim);
    sim.step();
    if (!shorts.active(0)) continue;
    const double i = shorts.current_a(0)[0];
    worst = std::max(worst, std::abs(i - want(sim.time_s())));
    largest = std::max(largest, std::abs(i));
  }
  // The first peak with the full offset: about 1 + exp(-pi R / (w L)) = 1.66 times the
  // symmetrical peak at X/R 7.5.
  EXPECT_GT(largest, 1.6 * std::abs(i_phasor));
  // Trapezoidal error: (w h)^2 / 12 of the 60 Hz part and (h / tau)^2 of the decay, times
  // ten, plus the 1 MOhm leak (mA), as the closing monitor's bound.
  const double tol = 10.0 * std::abs(i_phasor) * (std::pow(kOmega * kStepNs * 1e-9, 2) / 12.0 +
                                                  std::pow(kStepNs * 1e-9 / tau_s, 2)) + 0.01;
  EXPECT_LT(worst, tol) << "largest " << largest;
}

TEST(ShortCircuit, RefusesWhatDoesNotFitTheFeeder) {
  const auto error = [](ShortCircuit s) -> std::string {
    feeder::AssembledCircuit c = feeder::build_emt_circuit(source_and_bus());
    try {
      ShortCircuits shorts(c, {s}, {}, kStepNs);
    } catch (const ShortCircuitError& e) {
      EXPECT_EQ(e.index, 0u);
      return e.what();
    }
    return "";
  };
  ShortCircuit s = short_at_f({true, false, false}, true, 0.0, 0.0);
  s.bus = "nowhere";
  EXPECT_EQ(error(s), "bus 'nowhere' is not in the feeder");
  s = short_at_f({true, false, false}, true, -1.0, 0.0);
  EXPECT_NE(error(s).find("resistance"), std::string::npos);
  s = short_at_f({true, false, false}, false, 0.0, 0.0);
  EXPECT_NE(error(s).find("two phases"), std::string::npos);
  s = short_at_f({true, true, false}, false, 0.0, 0.0);
  s.off_ns = s.on_ns;
  EXPECT_NE(error(s).find("cleared after"), std::string::npos);
}

// An on-demand short at a declared fault point (nmg fault DIR short): its paths are in the
// matrix from the start, so the request only sets the resistances and the window; the same
// point takes a second, different short after the first clears, each measured afresh.
TEST(ShortCircuit, AFaultPointTakesOnDemandShortsOneAfterAnotherWithTheirOwnResistances) {
  feeder::AssembledCircuit c = feeder::build_emt_circuit(source_and_bus());
  ShortCircuits shorts(c, {}, {"f"}, kStepNs);
  ASSERT_EQ(shorts.size(), 1u);
  ASSERT_EQ(shorts.scheduled_count(), 0u);
  ShortCircuitMonitor monitor(shorts, {}, samples_per_cycle(kStepNs, 60.0));
  emt::Simulation sim(std::move(c.circuit), {.step_s = kStepNs * 1e-9});
  sim.initialize_zero_state();
  const auto unknowns = sim.system().size();
  const std::size_t nonzeros = sim.system().nonzeros();
  // SLG on a with 0.5 + 1.5 ohm over [10, 30) ms, then LL b-c with 0.25 ohm over [40, 60) ms.
  const ShortCircuit slg = short_at_f({true, false, false}, true, 0.5, 1.5);
  ShortCircuit ll = short_at_f({false, true, true}, false, 0.25, 0.0);
  ll.on_ns = 40'000'000;
  ll.off_ns = 60'000'000;
  ASSERT_EQ(shorts.start_on_demand(0, slg), "");
  double worst_slg = 0.0, worst_ll = 0.0, worst_idle = 0.0;
  sim::ShortMeasurement first;
  for (int k = 0; k < 3500; ++k) {
    if (k == 1750) {
      first = monitor.measurement(0);
      // Busy until cleared: a second request meanwhile is refused, and so is a phase the bus lacks.
      EXPECT_EQ(shorts.start_on_demand(0, ll), "");
    }
    if (k == 600) {
      EXPECT_NE(shorts.start_on_demand(0, ll).find("has not cleared"), std::string::npos);
    }
    shorts.apply_due(sim);
    sim.step();
    const double t = sim.time_s();
    const std::array<double, 3> i = shorts.current_a(0);
    const bool on = shorts.active(0);
    if (on && t < 0.035) worst_slg = std::max(worst_slg, std::abs(i[0] - source_v(0, t) / (kSourceOhm + 0.5 + 1.5)));
    if (on && t > 0.035) {
      const double i_b = (source_v(1, t) - source_v(2, t)) / (2.0 * kSourceOhm + 2.0 * 0.25);
      worst_ll = std::max({worst_ll, std::abs(i[1] - i_b), std::abs(i[2] + i_b)});
    }
    if (!on) worst_idle = std::max({worst_idle, std::abs(i[0]), std::abs(i[1]), std::abs(i[2])});
    monitor.after_step();
  }
  EXPECT_LT(worst_slg, 1e-2);  // Ohm's law to the open paths' mA leak, as the scheduled shorts
  EXPECT_LT(worst_ll, 1e-2);
  EXPECT_LT(worst_idle, 1e-2);
  const double slg_peak = kPeakV / 4.0, ll_peak = std::sqrt(3.0) * kPeakV / 4.5;
  EXPECT_NEAR(first.peak_current_a[0], slg_peak, 1e-3 * slg_peak);
  EXPECT_TRUE(std::isnan(first.peak_current_a[1]));
  const sim::ShortMeasurement second = monitor.measurement(0);
  EXPECT_TRUE(std::isnan(second.peak_current_a[0]));  // not faulted this time: measured afresh
  EXPECT_NEAR(second.peak_current_a[1], ll_peak, 1e-3 * ll_peak);
  EXPECT_EQ(sim.system().size(), unknowns);  // the pattern as built: no node, no entry added
  EXPECT_EQ(sim.system().nonzeros(), nonzeros);
  EXPECT_EQ(sim.stats().refactorizations, 4);  // two closings, two openings: one each
}

TEST(ShortCircuit, AFaultPointRefusesAPhaseItsBusLacksAndAnUnknownBus) {
  feeder::CircuitDescription d = source_and_bus();
  d.add_node({"g", 1, 2401.8});  // a one-phase bus (phase a), fed from bus f's phase a
  d.resistors.push_back({"rg", d.node("f", 1), d.node("g", 1), 1.0});
  feeder::AssembledCircuit c = feeder::build_emt_circuit(std::move(d));
  ShortCircuits shorts(c, {}, {"g"}, kStepNs);
  EXPECT_EQ(shorts.start_on_demand(0, {.bus = "g", .phases = {false, true, false}, .grounded = true, .on_ns = 0,
                                       .off_ns = 1'000'000}),
            "bus g has no phase b in the feeder");
  feeder::AssembledCircuit c2 = feeder::build_emt_circuit(source_and_bus());
  try {
    ShortCircuits none(c2, {}, {"f", "nowhere"}, kStepNs);
    ADD_FAILURE() << "an unknown fault point was accepted";
  } catch (const FaultPointError& e) {
    EXPECT_EQ(e.index, 1u);
    EXPECT_STREQ(e.what(), "bus 'nowhere' is not in the feeder");
  }
}

}  // namespace
}  // namespace nmg::emt_plant::test
