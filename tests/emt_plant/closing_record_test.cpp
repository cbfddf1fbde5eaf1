// The closing records of the EMT plant: breaker 13-18 (breaker 1) closes between MG1 and MG2
// with IBR1 at a commanded angle. Independent answers: the fundamental phasors of the two
// terminals over three whole cycles before closing (emt::fundamental_phasor), and the
// commanded delta, which turns all of island 1 and nothing of island 2 while the breaker is
// open (the islands are linear and apart; each inverter holds its capacitor voltage at V*
// angle delta against omega t).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <numbers>

#include "nmg/emt/phasor.hpp"
#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

constexpr double kSettle_s = 0.6;  // as in islanded_microgrid_test.cpp: P filter at e^-19
constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr std::uint16_t kBreaker13_18 = 1;
constexpr int kReferenceCycles = 3;  // 2500 samples at 20 us: whole cycles

// The terminals of 13-18, found without the monitor: bus 13 (in mg1, side a) and the other
// end of the switch line the layout put in series with line l13.
struct Terminals {
  std::vector<emt::NodeIndex> a, b;
  std::vector<int> phase;
};
Terminals terminals_13_18(const EmtPlantModel& plant) {
  const feeder::CircuitDescription& d = plant.circuit().description;
  for (const feeder::SwitchBranch& s : d.switches) {
    if (s.name != "line." + plant.network().layout.breaker("13-18").switch_line) continue;
    const bool a_is_13 = d.nodes()[static_cast<std::size_t>(s.a[0])].bus == "13";
    Terminals t{a_is_13 ? s.a : s.b, a_is_13 ? s.b : s.a, {}};
    for (emt::NodeIndex n : t.a) t.phase.push_back(d.nodes()[static_cast<std::size_t>(n)].phase);
    return t;
  }
  ADD_FAILURE() << "no switch for 13-18";
  return {};
}

// Per phase (a, b, c): angle of side a minus side b, deg, and |V_a| - |V_b| in % of 2401.8 V rms.
struct Reference {
  std::array<double, 3> angle_deg{}, v_diff_pct{};
  double v1_a_pu = 0.0, v1_b_pu = 0.0;  // |V1| of each side over nominal
  std::complex<double> u_a, u_b;        // V2/V1 of each side
};

std::complex<double> unbalance(const Phasors3& abc) {
  const Phasors3 seq = sequence_components(abc);  // zero, positive, negative
  return seq[2] / seq[1];
}

double positive_sequence_pu(const std::array<std::complex<double>, 3>& v, double v_nom_peak) {
  const std::complex<double> a = std::polar(1.0, 2.0 * std::numbers::pi / 3.0);
  return std::abs((v[0] + a * v[1] + a * a * v[2]) / 3.0) / v_nom_peak;
}
Reference reference_phasors(EmtPlantModel& plant, const Terminals& t) {
  const emt::Simulation& sim = plant.simulation();
  const SimTimeNs step_ns = std::llround(sim.step_s() * 1e9);
  const int steps = static_cast<int>(std::llround(kReferenceCycles / 60.0 / sim.step_s()));
  std::vector<std::vector<double>> a(t.a.size()), b(t.b.size());
  const double first_s = sim.time_s() + sim.step_s();
  for (int k = 0; k < steps; ++k) {
    plant.advance(plant.time_ns(), plant.time_ns() + step_ns);
    for (std::size_t p = 0; p < t.a.size(); ++p) {
      a[p].push_back(sim.node_voltage_v(t.a[p]));
      b[p].push_back(sim.node_voltage_v(t.b[p]));
    }
  }
  const double v_nom_peak = 4160.0 / std::sqrt(3.0) * std::numbers::sqrt2;
  Reference r;
  std::array<std::complex<double>, 3> side_a{}, side_b{};
  for (std::size_t p = 0; p < t.a.size(); ++p) {
    const auto va = emt::fundamental_phasor(a[p], first_s, sim.step_s(), 60.0);
    const auto vb = emt::fundamental_phasor(b[p], first_s, sim.step_s(), 60.0);
    const auto pole = static_cast<std::size_t>(t.phase[p] - 1);
    r.angle_deg[pole] = std::arg(va * std::conj(vb)) * kDeg;
    r.v_diff_pct[pole] = (std::abs(va) - std::abs(vb)) / v_nom_peak * 100.0;
    side_a[pole] = va;
    side_b[pole] = vb;
  }
  r.v1_a_pu = positive_sequence_pu(side_a, v_nom_peak);
  r.v1_b_pu = positive_sequence_pu(side_b, v_nom_peak);
  r.u_a = unbalance(side_a);
  r.u_b = unbalance(side_b);
  return r;
}

double mean(const std::array<double, 3>& x) { return (x[0] + x[1] + x[2]) / 3.0; }

// Closes 13-18 right after the reference cycles and runs the window out.
sim::ClosingMeasurement close_and_record(EmtPlantModel& plant) {
  plant.set_breaker(kBreaker13_18, true);
  run_for(plant, static_cast<double>(sim::kClosingWindowNs) * 1e-9);
  std::vector<sim::ClosingMeasurement> got = plant.take_closing_measurements(false);
  EXPECT_EQ(got.size(), 1u);
  return got.empty() ? sim::ClosingMeasurement{} : got[0];
}

double swing_of(const sim::ClosingMeasurement& r, std::uint16_t ibr) {
  for (const auto& [id, w] : r.p_swing_w)
    if (id == ibr) return w;
  ADD_FAILURE() << "no swing for IBR " << ibr;
  return 0.0;
}

// Tolerances. Record against reference (same steady state, the record's single cycle of
// N = 833 samples against the reference's 2500): the rounded window's image term, at most
// 4.0e-4 of each side's phasor (0.023 deg, 0.04 %), twice for two sides, doubled again for
// what the bound does not cover (harmonics, the e^-19 of the start). The commanded delta
// moves the reference angle by exactly delta in steady state, up to the residual of the
// settling (measured 3e-4 deg).
constexpr double kAngleTol_deg = 0.1;
constexpr double kDeltaTol_deg = 0.01;
constexpr double kVoltageTol_pct = 0.2;
constexpr double kSlipTol_hz = 0.01;

void expect_record_matches(const sim::ClosingMeasurement& r, const Reference& want, const std::string& what) {
  for (std::size_t p = 0; p < 3; ++p) {
    report(what + ": angle deg, phase " + std::to_string(p + 1) + " (reference " + std::to_string(want.angle_deg[p]) + ")",
           r.angle_diff_deg[p], std::to_string(kAngleTol_deg));
    EXPECT_NEAR(r.angle_diff_deg[p], want.angle_deg[p], kAngleTol_deg);
    EXPECT_NEAR(r.voltage_diff_pct[p], want.v_diff_pct[p], kVoltageTol_pct);
  }
  report(what + ": slip Hz", r.slip_hz, std::to_string(kSlipTol_hz));
  EXPECT_NEAR(r.slip_hz, 0.0, kSlipTol_hz);  // both inverters at omega nominal
  EXPECT_EQ(r.window_ns, sim::kClosingWindowNs);
}

TEST(ClosingRecords, AngleAcrossTheBreakerIsTheCommandedDeltaAndSetsTheInrush) {
  EmtPlantModel plant(test_config());
  const Terminals t = terminals_13_18(plant);
  ASSERT_EQ(t.a.size(), 3u);
  apply_fixed_references(plant);
  run_for(plant, kSettle_s);
  const Reference at_rest = reference_phasors(plant, t);  // both at delta 0: the islands' own drops
  const double offset_deg = mean(at_rest.angle_deg);
  report("13-18 open, both deltas 0: mean angle a - b deg", offset_deg, "-");

  // IBR1 turned by -offset: 13-18 in phase (on average over the poles).
  apply_fixed_references(plant, {{1, -offset_deg / kDeg}});
  run_for(plant, kSettle_s);
  const Reference in_phase = reference_phasors(plant, t);
  for (std::size_t p = 0; p < 3; ++p) {
    report("IBR1 turned by " + std::to_string(-offset_deg) + " deg: reference moved by, deg",
           in_phase.angle_deg[p] - at_rest.angle_deg[p], std::to_string(kDeltaTol_deg) + " around it");
    EXPECT_NEAR(in_phase.angle_deg[p], at_rest.angle_deg[p] - offset_deg, kDeltaTol_deg);
  }
  // What the synchronizers read every tick (TieVoltageMeter, a sliding one-cycle DFT) is
  // the positive sequence of the three-cycle reference phasors: within the image term of
  // the rounded window (4e-4), as for the record.
  std::vector<double> side_v_pu;
  plant.breaker_side_v_pu(side_v_pu);
  ASSERT_GE(side_v_pu.size(), 2u);  // breaker 1 first
  report("13-18 side a |V1| pu (reference " + std::to_string(in_phase.v1_a_pu) + ")", side_v_pu[0], "1e-3");
  report("13-18 side b |V1| pu (reference " + std::to_string(in_phase.v1_b_pu) + ")", side_v_pu[1], "1e-3");
  EXPECT_NEAR(side_v_pu[0], in_phase.v1_a_pu, 1e-3);
  EXPECT_NEAR(side_v_pu[1], in_phase.v1_b_pu, 1e-3);
  EXPECT_GT(in_phase.v1_a_pu, 0.9);  // energized: not a comparison of two zeros
  // And each side's unbalance V2/V1, which the unbalance matching reads.
  std::vector<double> side_u;
  plant.breaker_side_unbalance(side_u);
  ASSERT_GE(side_u.size(), 4u);
  report("13-18 side a |V2/V1| (reference " + std::to_string(std::abs(in_phase.u_a)) + ")",
         std::abs(std::complex<double>(side_u[0], side_u[1])), "1e-3 off the reference phasor");
  EXPECT_LT(std::abs(std::complex<double>(side_u[0], side_u[1]) - in_phase.u_a), 1e-3);
  EXPECT_LT(std::abs(std::complex<double>(side_u[2], side_u[3]) - in_phase.u_b), 1e-3);
  EXPECT_GT(std::abs(in_phase.u_a), 5e-3);  // the feeder's own unbalance: a real value, not zero
  const sim::ClosingMeasurement r0 = close_and_record(plant);
  expect_record_matches(r0, in_phase, "in phase");
  // The record's V1 difference is the same quantity, from its own DFT at the closing instant.
  EXPECT_NEAR(r0.voltage_diff_pos_seq_pct, 100.0 * (side_v_pu[0] - side_v_pu[1]), 0.05);

  // A new plant, IBR1 turned by 60 deg - offset.
  EmtPlantModel plant60(test_config());
  apply_fixed_references(plant60, {{1, (60.0 - offset_deg) / kDeg}});
  run_for(plant60, kSettle_s);
  const Reference at_60 = reference_phasors(plant60, t);
  for (std::size_t p = 0; p < 3; ++p) {
    report("IBR1 turned by " + std::to_string(60.0 - offset_deg) + " deg: reference moved by, deg",
           at_60.angle_deg[p] - at_rest.angle_deg[p], std::to_string(kDeltaTol_deg) + " around it");
    EXPECT_NEAR(at_60.angle_deg[p], at_rest.angle_deg[p] + 60.0 - offset_deg, kDeltaTol_deg);
  }
  const sim::ClosingMeasurement r60 = close_and_record(plant60);
  expect_record_matches(r60, at_60, "60 deg");

  // The inrush: 60 deg across the breaker is about 1 pu of voltage over the two islands'
  // impedance; in phase only the islands' magnitude differences drive a current.
  report("peak current in phase A", r0.peak_current_a, "-");
  report("peak current at 60 deg A", r60.peak_current_a, "> 5 x in phase");
  report("settled current in phase / at 60 deg A", r0.settled_current_a, std::to_string(r60.settled_current_a));
  EXPECT_GT(r60.peak_current_a, 5.0 * r0.peak_current_a);
  EXPECT_GT(r60.settled_current_a, r0.settled_current_a);
  EXPECT_LE(r60.settled_current_a, r60.peak_current_a);
  // The power swing: the two joined inverters swing, the others (apart) do not.
  const double swing1 = swing_of(r60, 1), swing2 = swing_of(r60, 2), swing3 = swing_of(r60, 3);
  report("P swing at 60 deg, IBR1 / IBR2 / IBR3 kW", swing1 / 1e3,
         std::to_string(swing2 / 1e3) + " / " + std::to_string(swing3 / 1e3));
  report("P swing in phase, IBR1 kW", swing_of(r0, 1) / 1e3, "-");
  EXPECT_GT(swing1, 5.0 * swing_of(r0, 1));
  EXPECT_GT(swing2, 5.0 * swing_of(r0, 2));
  // IBR3's island is apart, but still settling from the black start: 0.2 kW in 100 ms at
  // 0.7 s (4e-4 of its P) against 56 kW for IBR1.
  EXPECT_LT(swing3, 1e-2 * swing1);
  EXPECT_EQ(r60.p_swing_w.size(), plant60.ibrs().size());
}

// The run ends 30 ms into the window: the record comes out cut, once.
TEST(ClosingRecords, RunEndingHandsOutTheUnfinishedWindow) {
  EmtPlantModel plant(test_config());
  apply_fixed_references(plant);
  run_for(plant, 0.1);
  plant.set_breaker(kBreaker13_18, true);
  const SimTimeNs closed_at = plant.time_ns();
  for (int k = 0; k < 3; ++k) plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns);
  EXPECT_TRUE(plant.take_closing_measurements(false).empty());
  const std::vector<sim::ClosingMeasurement> got = plant.take_closing_measurements(true);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].breaker_id, kBreaker13_18);
  EXPECT_EQ(got[0].close_time_ns, closed_at);
  EXPECT_EQ(got[0].window_ns, 3 * kControlPeriod_ns);
  EXPECT_TRUE(plant.take_closing_measurements(true).empty());
}

// The unbalance matching's actuator through the plant: an unbalance command to IBR1
// (V2/V1 at its PCC, converted to the capacitor through the slot transformer's +-30 deg)
// moves the MG1 end of 13-18 in the commanded direction and leaves the MG2 end alone.
// A wrong transformer rotation (the capacitor's V2/V1 taken as the PCC's) would turn it
// by 60 deg.
TEST(ClosingRecords, AnUnbalanceCommandMovesItsOwnSideOfTheTieInTheCommandedDirection) {
  EmtPlantModel plant(test_config());
  const Terminals t = terminals_13_18(plant);
  apply_fixed_references(plant);
  run_for(plant, kSettle_s);
  const Reference before = reference_phasors(plant, t);
  const std::complex<double> n = std::polar(0.02, 0.5);
  plant.apply_command({.ibr_id = 1,
                       .omega_rad_s = kNominalOmega_rad_s,
                       .v_peak_v = plant.inverter(1).params().rating.v_peak_v(),
                       .delta_rad = 0.0,
                       .unbalance_re = n.real(),
                       .unbalance_im = n.imag()});
  run_for(plant, kSettle_s);
  const Reference after = reference_phasors(plant, t);
  const std::complex<double> moved_a = after.u_a - before.u_a, moved_b = after.u_b - before.u_b;
  report("IBR1 unbalance 0.02 at 28.6 deg: 13-18 side a moved by |du|", std::abs(moved_a), "0.3-1 |n|");
  report("  ... turned from n by, deg", std::arg(moved_a / n) * kDeg, "25");
  report("  side b moved by |du|", std::abs(moved_b), "0.01 |n|");
  // The inverter's voltage loop tracks a 120 Hz dq term with a gain below one
  // (UnbalanceReference.*: 0.71 at 0.5 pu load), and the slot transformer's leakage and
  // the lines to bus 13 take more, so the gain is between 0.3 and 1; the direction is the
  // commanded one within 25 deg (a missing or doubled +60 deg would be 60 deg off).
  EXPECT_GT(std::abs(moved_a), 0.3 * std::abs(n));
  EXPECT_LT(std::abs(moved_a), 1.0 * std::abs(n));
  EXPECT_LT(std::abs(std::arg(moved_a / n)) * kDeg, 25.0);
  EXPECT_LT(std::abs(moved_b), 0.01 * std::abs(n));  // the islands are apart
}

}  // namespace
}  // namespace nmg::emt_plant::test
