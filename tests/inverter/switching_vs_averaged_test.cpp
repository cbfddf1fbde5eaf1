// The switching bridge delivers the same fundamental P and Q as the averaged one, with
// the same control; its ripple and THD are reported.
#include <gtest/gtest.h>

#include "inverter_test_support.hpp"

namespace nmg::inverter::test {
namespace {

struct Fundamentals {
  std::complex<double> s_va;
  double thd_i_f, thd_i_g, thd_v_c, ripple_i_f_pp_a;
};

double thd(const std::vector<double>& x, std::complex<double> fundamental) {
  double sq = 0.0;
  for (double v : x) sq += v * v;
  const double rms2 = sq / static_cast<double>(x.size());
  const double fund2 = 0.5 * std::norm(fundamental);
  return std::sqrt(std::max(0.0, rms2 - fund2) / fund2);
}

Fundamentals run_model(BridgeModel model) {
  InverterParams p;  // 10 kHz carrier, control sampled twice per carrier period
  const double step = 5e-6, f = p.rating.frequency_hz;
  LoadRig rig = make_load_rig(p, step, 0.7, 0.35);
  rig.inv->set_model(model);
  rig.inv->set_references(p.rating.omega_rad_s(), p.rating.v_peak_v(), 0.0);
  Waves v_c, i_f, i_g;
  const double t_window = 0.3;
  run(rig, 0.4, [&] {
    if (rig.sim->time_s() > t_window + 0.5 * step) {
      // Phase-to-star: the switched bridge's common-mode voltage moves every LV node
      // against ground (the star floats), it is not part of the filter voltage.
      const double v_star = rig.sim->node_voltage_v(rig.inv->handles().capacitor_star);
      v_c.push(node_voltages(*rig.sim, rig.inv->handles().filter_nodes) - emt::Vec<3>::Constant(v_star));
      i_f.push(rig.inv->handles().bridge->current_a());
      i_g.push(rig.inv->handles().grid_inductor->series_current_a());
    }
  });
  const double t0 = t_window + step;
  Fundamentals out{fundamental_power(v_c, i_g, t0, step, f), 0, 0, 0, 0};
  const std::complex<double> i_f1 = i_f.phasor(0, t0, step, f);
  out.thd_i_f = thd(i_f.x[0], i_f1);
  out.thd_i_g = thd(i_g.x[0], i_g.phasor(0, t0, step, f));
  out.thd_v_c = thd(v_c.x[0], v_c.phasor(0, t0, step, f));
  double lo = 1e300, hi = -1e300;
  for (std::size_t n = 0; n < i_f.x[0].size(); ++n) {
    const double residual = i_f.x[0][n] - (i_f1 * std::polar(1.0, 2.0 * kPi * f * (t0 + static_cast<double>(n) * step))).real();
    lo = std::min(lo, residual);
    hi = std::max(hi, residual);
  }
  out.ripple_i_f_pp_a = hi - lo;
  return out;
}

TEST(SwitchingVsAveraged, FundamentalActiveAndReactivePowerAgreeWithinOnePercent) {
  const Fundamentals avg = run_model(BridgeModel::averaged);
  const Fundamentals sw = run_model(BridgeModel::switching);
  const double rated = InverterParams{}.rating.rated_va, i_base = InverterParams{}.rating.i_peak_a();
  std::printf("[ SwitchingVsAveraged ] P avg %.1f kW, sw %.1f kW (%.3f %%); Q avg %.1f kvar, sw %.1f kvar (%.3f %%)\n",
              1e-3 * avg.s_va.real(), 1e-3 * sw.s_va.real(), 100.0 * (sw.s_va.real() / avg.s_va.real() - 1.0),
              1e-3 * avg.s_va.imag(), 1e-3 * sw.s_va.imag(), 100.0 * (sw.s_va.imag() / avg.s_va.imag() - 1.0));
  std::printf("[ SwitchingVsAveraged ] switching at 10 kHz, 5 us step: i_f ripple %.1f A pp (%.1f %% of rated peak), "
              "THD i_f %.2f %%, i_g %.2f %%, v_c %.2f %% (averaged: %.3f %%, %.3f %%, %.3f %%)\n",
              sw.ripple_i_f_pp_a, 100.0 * sw.ripple_i_f_pp_a / i_base, 100.0 * sw.thd_i_f, 100.0 * sw.thd_i_g,
              100.0 * sw.thd_v_c, 100.0 * avg.thd_i_f, 100.0 * avg.thd_i_g, 100.0 * avg.thd_v_c);
  EXPECT_NEAR(sw.s_va.real(), avg.s_va.real(), 0.01 * std::abs(avg.s_va.real()));
  EXPECT_NEAR(sw.s_va.imag(), avg.s_va.imag(), 0.01 * std::abs(avg.s_va.imag()));
  // Sanity of the operating point: the load draws 0.7 pu at 1 pu; at its terminal the
  // voltage is a few percent lower (drop over L_g), hence the 4 % band.
  EXPECT_NEAR(avg.s_va.real(), 0.7 * rated, 0.04 * rated);
  // The switching model must actually switch: ripple well above the averaged model's.
  EXPECT_GT(sw.thd_i_f, 10.0 * avg.thd_i_f);
}

}  // namespace
}  // namespace nmg::inverter::test
