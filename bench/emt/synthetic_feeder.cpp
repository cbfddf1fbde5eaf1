#include "synthetic_feeder.hpp"

#include <string>

#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"

namespace nmg::emt::bench {

namespace {

// IEEE 123 line configuration 1, per mile.
LineParameters<3> config1_section(double length_mi) {
  Mat<3> r, x, c;
  r << 0.4576, 0.1560, 0.1535, 0.1560, 0.4666, 0.1580, 0.1535, 0.1580, 0.4615;
  x << 1.0780, 0.5017, 0.3849, 0.5017, 1.0482, 0.4236, 0.3849, 0.4236, 1.0651;
  c << 2.8517, -0.9203, -0.3508, -0.9203, 3.0046, -0.5850, -0.3508, -0.5850, 2.7113;
  return LineParameters<3>::per_length(r, x, c * 5.28e-9, length_mi, 60.0);
}

// Main chain with a lateral every fourth bus, like a feeder's trunk and branches.
int parent_of(int bus) { return bus % 4 == 0 ? bus / 2 : bus - 1; }

}  // namespace

SyntheticFeeder make_synthetic_feeder(int buses, double step_s, SwitchingDamping damping) {
  Circuit c;
  std::vector<Nodes<3>> bus(static_cast<std::size_t>(buses));
  for (int k = 0; k < buses; ++k) bus[static_cast<std::size_t>(k)] = c.add_three_phase_bus("b" + std::to_string(k));
  c.add<SinusoidalVoltageSource<3>>("source", bus[0], ground_nodes<3>(), balanced_phasors(4160.0, 0.0), 60.0);
  SyntheticFeeder f;
  for (int k = 1; k < buses; ++k) {
    const auto& here = bus[static_cast<std::size_t>(k)];
    const auto& up = bus[static_cast<std::size_t>(parent_of(k))];
    if (k % 21 == 0) {
      f.breakers.push_back(&c.add<Breaker<3>>("brk" + std::to_string(k), up, here, true));
    } else {
      c.add<LineSection<3>>("line" + std::to_string(k), up, here, config1_section(0.02 + 0.01 * (k % 7)));
    }
    const double p_w = 5e3 + 1e3 * (k % 5);
    const auto za = PhaseImpedance::from_power(p_w, 0.5 * p_w, 2400.0, 60.0);
    const auto zb = PhaseImpedance::from_power(0.7 * p_w, 0.3 * p_w, 2400.0, 60.0);
    const auto zc = PhaseImpedance::from_power(1.2 * p_w, 0.6 * p_w, 2400.0, 60.0);
    c.add<ImpedanceLoad<3>>("load" + std::to_string(k), wye_terminals<3>(here, kGround), std::array{za, zb, zc});
  }
  f.sim = std::make_unique<Simulation>(std::move(c), SimulationOptions{.step_s = step_s, .switching_damping = damping});
  return f;
}

}  // namespace nmg::emt::bench
