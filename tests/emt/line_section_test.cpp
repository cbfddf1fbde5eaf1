// A coupled three-phase line section in EMT against the phasor solution V = Z I of the
// same circuit, computed here independently with complex Eigen.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "emt_test_support.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"
#include "overhead_line_data.hpp"

namespace nmg::emt::test {
namespace {

using C = std::complex<double>;

struct PhaseLoad {
  double p_w, q_var;
};
constexpr double kVln = 2400.0;
constexpr std::array<PhaseLoad, 3> kLoads = {{{300e3, 150e3}, {200e3, 80e3}, {150e3, -60e3}}};
constexpr double kLengthMi = 1.5;

TEST(LineSection, SteadyStatePhasorsMatchCoupledImpedanceSolution) {
  Circuit circuit;
  const Nodes<3> a = circuit.add_three_phase_bus("a");
  const Nodes<3> b = circuit.add_three_phase_bus("b");
  const CVec<3> e = balanced_phasors(4160.0, 0.0);
  circuit.add<SinusoidalVoltageSource<3>>("source", a, ground_nodes<3>(), e, kF60);
  auto& line = circuit.add<LineSection<3>>(
      "line", a, b, LineParameters<3>::per_length(config1_r_ohm_per_mile(), config1_x_ohm_per_mile(),
                                                  config1_c_f_per_mile(), kLengthMi, kF60));
  std::array<PhaseImpedance, 3> z{};
  for (std::size_t k = 0; k < 3; ++k) z[k] = PhaseImpedance::from_power(kLoads[k].p_w, kLoads[k].q_var, kVln, kF60);
  circuit.add<ImpedanceLoad<3>>("load", wye_terminals<3>(b, kGround), z);
  Simulation sim(std::move(circuit), {kStep800});

  // Independent phasor solution: (Y_series + Y_shunt/2 + Y_load) V_b = Y_series V_a.
  const CMat<3> z_series = kLengthMi * (config1_r_ohm_per_mile().cast<C>() + C(0, 1) * config1_x_ohm_per_mile().cast<C>());
  const CMat<3> y_series = z_series.inverse();
  const CMat<3> y_half_shunt = C(0, kW60 * kLengthMi / 2) * config1_c_f_per_mile().cast<C>();
  CMat<3> y_load = CMat<3>::Zero();
  for (int k = 0; k < 3; ++k) y_load(k, k) = C(kLoads[static_cast<std::size_t>(k)].p_w, -kLoads[static_cast<std::size_t>(k)].q_var) / (kVln * kVln);
  const CVec<3> v_b = (y_series + y_half_shunt + y_load).partialPivLu().solve(y_series * e);
  const CVec<3> i_series = y_series * (e - v_b);

  // From rest; the slowest mode (load L through the line R) has tau ~ 0.15 s, so 2.5 s
  // leaves e^-16 of it. Then one cycle for the DFT.
  for (int k = 0; k < 120000; ++k) sim.step();
  std::array<std::vector<double>, 3> v, i;
  const double t0 = sim.time_s() + sim.step_s();
  for (int k = 0; k < 800; ++k) {
    sim.step();
    for (std::size_t p = 0; p < 3; ++p) {
      v[p].push_back(sim.node_voltage_v(b[p]));
      i[p].push_back(line.series_current_a()[static_cast<int>(p)]);
    }
  }
  // Trapezoidal warping of every reactance: (wh)^2/12 = 5e-6; tolerance 10 times that.
  const double tol = 10.0 * trapezoidal_relative_error(kW60 * kStep800);
  for (std::size_t p = 0; p < 3; ++p) {
    const C v_emt = fundamental_phasor(v[p], t0, kStep800, kF60);
    const C i_emt = fundamental_phasor(i[p], t0, kStep800, kF60);
    report("line: receiving-end voltage phase " + std::to_string(p) + " rel error", rel_error(v_emt, v_b[static_cast<int>(p)]), tol);
    report("line: series current phase " + std::to_string(p) + " rel error", rel_error(i_emt, i_series[static_cast<int>(p)]), tol);
    EXPECT_LT(rel_error(v_emt, v_b[static_cast<int>(p)]), tol);
    EXPECT_LT(rel_error(i_emt, i_series[static_cast<int>(p)]), tol);
  }
  // The coupling matters: with a diagonal Z the phase-b voltage would differ by far more.
  const CMat<3> z_diag = z_series.diagonal().asDiagonal();
  const CVec<3> v_b_uncoupled = (z_diag.inverse() + y_half_shunt + y_load).partialPivLu().solve(z_diag.inverse() * e);
  EXPECT_GT(rel_error(v_b_uncoupled[1], v_b[1]), 100 * tol);
}

}  // namespace
}  // namespace nmg::emt::test
