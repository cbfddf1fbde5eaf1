// The bridge branch across critically damped switching steps, against the same filter
// built from the engine's generic elements: an ideal voltage source at a bridge node,
// a resistor and an inductor per phase. Both carry a capacitor and a switched load at
// the filter node; a breaker closes and opens it. With the bridge voltage constant
// across each event (the exact average of a piecewise-linear waveform otherwise), both
// integrate the same volt-seconds: the bridge branch's own backward-Euler source term
// (G e_avg per half step) is checked against the generic source and inductor.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <string>

#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/simulation.hpp"
#include "nmg/inverter/bridge_branch.hpp"

namespace nmg::inverter::test {
namespace {

constexpr double kRf_ohm = 0.05, kLf_h = 0.5e-3, kCf_f = 50e-6, kLoad_ohm = 2.0, kStep_s = 20e-6;
constexpr int kRampSteps = 100, kCloseStep = 300, kOpenStep = 600, kSteps = 900;

// Bridge voltage at the end of step n: a ramp to a constant, so that each event's step
// has a constant bridge voltage.
emt::Vec<3> bridge_voltage_v(int n) {
  const double ramp = std::min(1.0, static_cast<double>(n) / kRampSteps);
  return emt::Vec<3>(400.0, -150.0, -250.0) * ramp;
}

// The filter node f (capacitor to ground) and a load behind an open breaker.
emt::Breaker<3>& add_filter_and_switched_load(emt::Circuit& c, const emt::Nodes<3>& f) {
  const emt::Nodes<3> load = c.add_three_phase_bus("load");
  for (std::size_t k = 0; k < 3; ++k) {
    c.add<emt::Capacitor>("cf" + std::to_string(k), f[k], emt::kGround, kCf_f);
    c.add<emt::Resistor>("rl" + std::to_string(k), load[k], emt::kGround, kLoad_ohm);
  }
  return c.add<emt::Breaker<3>>("brk", f, load, false);
}

TEST(BridgeBranchDamping, CriticallyDampedStepsMatchGenericSourceResistorAndInductor) {
  emt::Circuit a;
  const emt::Nodes<3> fa = a.add_three_phase_bus("f");
  auto& bridge = a.add<BridgeBranch>("bridge", fa, kRf_ohm, kLf_h, kStep_s);
  auto& brk_a = add_filter_and_switched_load(a, fa);
  emt::Simulation sim_a(std::move(a), {.step_s = kStep_s});

  emt::Circuit b;
  const emt::Nodes<3> fb = b.add_three_phase_bus("f"), bridge_node = b.add_three_phase_bus("bridge"),
                      mid = b.add_three_phase_bus("mid");
  auto& source = b.add<emt::ControlledSource<3>>("e", emt::SourceKind::voltage, bridge_node, emt::ground_nodes<3>());
  std::array<emt::Inductor*, 3> inductor{};
  for (std::size_t k = 0; k < 3; ++k) {
    b.add<emt::Resistor>("rf" + std::to_string(k), bridge_node[k], mid[k], kRf_ohm);
    inductor[k] = &b.add<emt::Inductor>("lf" + std::to_string(k), mid[k], fb[k], kLf_h);
  }
  auto& brk_b = add_filter_and_switched_load(b, fb);
  emt::Simulation sim_b(std::move(b), {.step_s = kStep_s});

  double worst = 0.0, scale = 0.0;
  for (int n = 0; n < kSteps; ++n) {
    if (n == kCloseStep || n == kOpenStep) {
      sim_a.set_switch(brk_a, n == kCloseStep);
      sim_b.set_switch(brk_b, n == kCloseStep);
    }
    // The trapezoidal rule integrates the generic source as the ramp between e(n) and
    // e(n+1); the bridge branch takes that ramp's exact average.
    bridge.set_step_average_voltage(0.5 * (bridge_voltage_v(n) + bridge_voltage_v(n + 1)));
    source.set_value(bridge_voltage_v(n + 1));
    sim_a.step();
    sim_b.step();
    for (std::size_t k = 0; k < 3; ++k) {
      const double i_b = inductor[k]->current_a();
      worst = std::max(worst, std::abs(bridge.current_a()[static_cast<int>(k)] - i_b));
      scale = std::max(scale, std::abs(i_b));
    }
  }
  EXPECT_EQ(sim_a.stats().critically_damped_steps, 2);
  EXPECT_EQ(sim_b.stats().critically_damped_steps, 2);
  // Two formulations of the same difference equations: rounding only.
  std::cout << "[ measured ] bridge branch vs generic elements, max current difference " << worst << " A of "
            << scale << " A (tolerance " << 1e-9 * scale << ")\n";
  EXPECT_LT(worst, 1e-9 * scale);
}

}  // namespace
}  // namespace nmg::inverter::test
