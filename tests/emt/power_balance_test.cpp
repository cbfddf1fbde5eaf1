// Energy conservation on a small unbalanced three-phase network: the active power of
// the source equals the power of every resistance in the network (loads, line series
// resistance, closed breaker) within 0.1 %.
#include <gtest/gtest.h>

#include "emt_test_support.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"
#include "overhead_line_data.hpp"

namespace nmg::emt::test {
namespace {

TEST(PowerBalance, SourcePowerEqualsLoadsPlusLossesOnUnbalancedNetwork) {
  Circuit c;
  const Nodes<3> s = c.add_three_phase_bus("s"), b2 = c.add_three_phase_bus("b2"), b4 = c.add_three_phase_bus("b4"),
                 b5 = c.add_three_phase_bus("b5");
  const Nodes<2> b3 = {c.add_node("b3.2"), c.add_node("b3.3")};
  const NodeIndex floating_neutral = c.add_node("b4.n");
  auto& src = c.add<SinusoidalVoltageSource<3>>("source", s, ground_nodes<3>(), balanced_phasors(4160.0, 0.0), kF60);
  const Mat<3> r = config1_r_ohm_per_mile(), x = config1_x_ohm_per_mile(), cap = config1_c_f_per_mile();
  auto& l1 = c.add<LineSection<3>>("l1", s, b2, LineParameters<3>::per_length(r, x, cap, 0.8, kF60));
  auto& l3 = c.add<LineSection<3>>("l3", b2, b4, LineParameters<3>::per_length(r, x, cap, 0.5, kF60));
  // Two-phase lateral on phases b and c.
  auto& l2 = c.add<LineSection<2>>("l2", Nodes<2>{b2[1], b2[2]}, b3,
                                   LineParameters<2>::per_length(r.bottomRightCorner<2, 2>(), x.bottomRightCorner<2, 2>(),
                                                                 cap.bottomRightCorner<2, 2>(), 0.3, kF60));
  auto pq = [](double p, double q, double v) { return PhaseImpedance::from_power(p, q, v, kF60); };
  std::vector<const ImpedanceLoad<3>*> loads3;
  loads3.push_back(&c.add<ImpedanceLoad<3>>("wye_b2", wye_terminals<3>(b2, kGround),
                                            std::array{pq(200e3, 90e3, 2400), pq(120e3, 60e3, 2400), pq(50e3, 0, 2400)}));
  loads3.push_back(&c.add<ImpedanceLoad<3>>("delta_b4", delta_terminals(b4),
                                            std::array{pq(90e3, 40e3, 4160), pq(60e3, 20e3, 4160), pq(30e3, 30e3, 4160)}));
  loads3.push_back(&c.add<ImpedanceLoad<3>>("floating_wye_b4", wye_terminals<3>(b4, floating_neutral),
                                            std::array{pq(40e3, 10e3, 2400), pq(20e3, 5e3, 2400), pq(60e3, 30e3, 2400)}));
  loads3.push_back(&c.add<ImpedanceLoad<3>>("capacitor_b4", wye_terminals<3>(b4, kGround),
                                            std::array{pq(0, -100e3, 2400), pq(0, -100e3, 2400), pq(0, -100e3, 2400)}));
  loads3.push_back(&c.add<ImpedanceLoad<3>>("wye_b5", wye_terminals<3>(b5, kGround),
                                            std::array{pq(30e3, 15e3, 2400), pq(30e3, 15e3, 2400), pq(10e3, 5e3, 2400)}));
  auto& ab = c.add<ImpedanceLoad<1>>("a_b2", wye_terminals<1>({b2[0]}, kGround), std::array{pq(50e3, 20e3, 2400)});
  auto& bc = c.add<ImpedanceLoad<1>>("bc_b3", BranchTerminals<1>{{b3[0]}, {b3[1]}}, std::array{pq(80e3, 30e3, 4160)});
  const BreakerParameters bp{};
  auto& brk = c.add<Breaker<3>>("brk", b4, b5, true, bp);
  Simulation sim(std::move(c), {kStep800});

  for (int k = 0; k < 120000; ++k) sim.step();  // 2.5 s: transients gone
  double p_source = 0.0, p_loads = 0.0, p_lines = 0.0, p_breaker = 0.0;
  auto resistive_power = [](const auto& load) { return load.resistive_current_a().dot(load.voltage_v()); };
  for (int k = 0; k < 800; ++k) {  // mean over one cycle
    sim.step();
    p_source += src.current_a().dot(src.voltage_v());
    for (const auto* load : loads3) p_loads += resistive_power(*load);
    p_loads += resistive_power(ab) + resistive_power(bc);
    // i^T R i with the section resistance (per-mile matrix times length).
    p_lines += l1.series_current_a().dot(0.8 * r * l1.series_current_a());
    p_lines += l3.series_current_a().dot(0.5 * r * l3.series_current_a());
    p_lines += l2.series_current_a().dot(0.3 * r.bottomRightCorner<2, 2>() * l2.series_current_a());
    p_breaker += bp.closed_r_ohm * brk.current_a().squaredNorm();
  }
  const double consumed = p_loads + p_lines + p_breaker;
  const double mismatch = std::abs(p_source - consumed) / p_source;
  report("power balance: source " + std::to_string(p_source / 800e3) + " kW, lines " + std::to_string(p_lines / 800e3) +
             " kW, relative mismatch",
         mismatch, 1e-3);
  EXPECT_LT(mismatch, 1e-3);
  EXPECT_GT(p_lines / p_source, 1e-3);  // the losses are large enough to matter
}

}  // namespace
}  // namespace nmg::emt::test
