// Sources set from outside each step (the inverter's interface) act in the same step,
// without a restamp, against Ohm's law.
#include <gtest/gtest.h>

#include "emt_test_support.hpp"
#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/controlled_source.hpp"

namespace nmg::emt::test {
namespace {

TEST(ControlledSource, InjectedCurrentSetEachStepGivesOhmicVoltageInThatStep) {
  Circuit c;
  const Nodes<3> n = c.add_three_phase_bus("pcc");
  for (std::size_t k = 0; k < 3; ++k) c.add<Resistor>("r" + std::to_string(k), n[k], kGround, 2.0 + static_cast<double>(k));
  auto& src = c.add<ControlledSource<3>>("inverter", SourceKind::current, n, ground_nodes<3>());
  Simulation sim(std::move(c), {20e-6});
  for (int step = 0; step < 50; ++step) {
    const Vec<3> i(0.1 * step, -0.2 * step, 3.0);
    src.set_value(i);
    sim.step();
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(sim.node_voltage_v(n[static_cast<std::size_t>(k)]), i[k] * (2.0 + k), 1e-12);
  }
  EXPECT_EQ(sim.stats().refactorizations, 0);
}

TEST(ControlledSource, ImposedVoltageBehindSeriesResistanceDividesAsTheveninSource) {
  constexpr double r_series = 0.5, r_load = 4.5;
  Circuit c;
  const NodeIndex pos = c.add_node("bridge"), neg = c.add_node("midpoint");
  c.add<Resistor>("load", pos, neg, r_load);
  c.add<Resistor>("midpoint_ground", neg, kGround, 1.0);
  auto& src = c.add<ControlledSource<1>>("bridge", SourceKind::voltage, Nodes<1>{pos}, Nodes<1>{neg}, r_series);
  Simulation sim(std::move(c), {20e-6});
  for (double e : {100.0, -50.0, 0.0, 730.0}) {
    src.set_value(Vec<1>::Constant(e));
    sim.step();
    EXPECT_NEAR(src.current_a()[0], e / (r_series + r_load), 1e-12);
    EXPECT_NEAR(src.voltage_v()[0], e * r_load / (r_series + r_load), 1e-10);
  }
}

}  // namespace
}  // namespace nmg::emt::test
