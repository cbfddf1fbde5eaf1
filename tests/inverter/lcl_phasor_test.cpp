// The averaged bridge with a fixed open-loop modulation drives the LCL filter and an RL
// load exactly as the phasor solution of the same circuit says.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "inverter_test_support.hpp"

namespace nmg::inverter::test {
namespace {

using C = std::complex<double>;

TEST(LclPhasor, AveragedOpenLoopOutputCurrentMatchesNodalPhasorSolution) {
  InverterParams p;
  p.control.sample_period_s = 20e-6;  // a new modulation every step
  const double step = 20e-6, f = p.rating.frequency_hz, w = 2.0 * kPi * f;
  const double m_peak = 0.85, delta = 0.3;
  LoadRig rig = make_load_rig(p, step, 0.6, 0.3);
  rig.inv->set_references(w, 0.0, delta);
  rig.inv->set_open_loop_modulation(m_peak);

  // Phasor answer: 7 nodes (filter a-c, load a-c, capacitor star; the floating load
  // neutral carries nothing in a balanced set and is left out), complex nodal analysis.
  const LclFilterSi s = p.filter_si();
  const C j(0.0, 1.0);
  const C y_f = 1.0 / C(s.r_f_ohm, w * s.l_f_h), y_g = 1.0 / C(s.r_g_ohm, w * s.l_g_h), y_c = j * w * s.c_f_f;
  const auto z = emt::PhaseImpedance::from_power(0.6e6 / 3.0, 0.3e6 / 3.0, 480.0 / std::sqrt(3.0), f);
  const C y_load = 1.0 / z.r_ohm + 1.0 / (j * w * z.l_h);
  Eigen::Matrix<C, 7, 7> y = Eigen::Matrix<C, 7, 7>::Zero();
  Eigen::Matrix<C, 7, 1> rhs = Eigen::Matrix<C, 7, 1>::Zero();
  const C a = std::polar(1.0, -2.0 * kPi / 3.0);
  // Open-loop bridge phasor: m V_dc / 2 at the reference angle (mid-interval held samples,
  // ZOH sinc 1 - (w h)^2 / 24 = 1 - 2.4e-6, negligible).
  const C e_a = std::polar(m_peak * 0.5 * p.v_dc_v, delta);
  for (int k = 0; k < 3; ++k) {
    const int fk = k, lk = 3 + k, star = 6;
    y(fk, fk) += y_f + y_g + y_c;
    y(fk, lk) -= y_g;
    y(lk, fk) -= y_g;
    y(lk, lk) += y_g + y_load;
    y(fk, star) -= y_c;
    y(star, fk) -= y_c;
    y(star, star) += y_c;
    rhs(fk) = y_f * e_a * std::pow(a, k);
  }
  const Eigen::Matrix<C, 7, 1> v = y.partialPivLu().solve(rhs);

  // 2 s from rest: the lightly damped LCL resonance (tau = 2 L_f / R_f ~ 0.14 s, faster
  // with the load) has decayed below 1e-5; DFT over the last 6 cycles.
  Waves i_f, i_g;
  const double t_window = 2.0 - 0.1;
  run(rig, 2.0, [&] {
    if (rig.sim->time_s() > t_window + 0.5 * step) {
      i_f.push(rig.inv->handles().bridge->current_a());
      i_g.push(rig.inv->handles().grid_inductor->series_current_a());
    }
  });
  for (int k = 0; k < 3; ++k) {
    const C i_g_expected = (v(k) - v(3 + k)) * y_g;
    const C i_f_expected = (e_a * std::pow(a, k) - v(k)) * y_f;
    const C i_g_emt = i_g.phasor(k, t_window + step, step, f);
    const C i_f_emt = i_f.phasor(k, t_window + step, step, f);
    // 0.5 % (the brief); the trapezoidal rule's own error is (w h)^2 / 12 = 5e-6.
    EXPECT_LT(std::abs(i_g_emt - i_g_expected) / std::abs(i_g_expected), 5e-3) << "phase " << k;
    EXPECT_LT(std::abs(i_f_emt - i_f_expected) / std::abs(i_f_expected), 5e-3) << "phase " << k;
    if (k == 0)
      std::printf("[ LclPhasor ] |I_g| EMT %.3f A, phasor %.3f A, rel. error %.2e\n", std::abs(i_g_emt),
                  std::abs(i_g_expected), std::abs(i_g_emt - i_g_expected) / std::abs(i_g_expected));
  }
}

}  // namespace
}  // namespace nmg::inverter::test
