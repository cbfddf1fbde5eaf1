#pragma once
// Shared rig of the inverter tests: one inverter whose LV terminal feeds a balanced
// floating-wye R || L load (floating, so the switched bridge's common-mode voltage
// drives no zero-sequence current, as behind the real delta winding), plus waveform
// helpers that do not use the library's own transforms or meters.

#include <cmath>
#include <complex>
#include <functional>
#include <memory>
#include <numbers>
#include <vector>

#include "nmg/emt/phasor.hpp"
#include "nmg/inverter/grid_forming_inverter.hpp"

namespace nmg::inverter::test {

inline constexpr double kPi = std::numbers::pi;

struct LoadRig {
  std::unique_ptr<GridFormingInverter> inv;
  std::unique_ptr<emt::Simulation> sim;
  emt::ImpedanceLoad<3>* load = nullptr;
  emt::Nodes<3> bus{};
};

/// p_pu, q_pu of the load at rated voltage (pu of the inverter rating).
/// extra adds further elements at the load bus before the simulation is built.
inline LoadRig make_load_rig(const InverterParams& p, double step_s, double p_pu, double q_pu,
                             const std::function<void(emt::Circuit&, const emt::Nodes<3>&)>& extra = {}) {
  LoadRig rig;
  rig.inv = std::make_unique<GridFormingInverter>(p, step_s);
  emt::Circuit c;
  rig.bus = c.add_three_phase_bus("load");
  const emt::NodeIndex neutral = c.add_node("load.n");
  rig.inv->attach(c, "ibr", rig.bus);
  const double v_phase_rms = p.rating.v_ll_rms / std::sqrt(3.0);
  const auto z = emt::PhaseImpedance::from_power(p_pu * p.rating.rated_va / 3.0, q_pu * p.rating.rated_va / 3.0,
                                                 v_phase_rms, p.rating.frequency_hz);
  rig.load = &c.add<emt::ImpedanceLoad<3>>("load", emt::wye_terminals<3>(rig.bus, neutral), std::array{z, z, z});
  if (extra) extra(c, rig.bus);
  rig.sim = std::make_unique<emt::Simulation>(std::move(c), emt::SimulationOptions{step_s});
  return rig;
}

/// Runs for `seconds`, calling on_step after every step.
inline void run(LoadRig& rig, double seconds, const std::function<void()>& on_step = {}) {
  const auto steps = static_cast<long>(std::llround(seconds / rig.sim->step_s()));
  for (long n = 0; n < steps; ++n) {
    rig.inv->before_step(rig.sim->time_s());
    rig.sim->step();
    rig.inv->after_step(*rig.sim);
    if (on_step) on_step();
  }
}

/// Three-phase waveforms sampled at every step.
struct Waves {
  std::array<std::vector<double>, 3> x;
  void push(const emt::Vec<3>& v) {
    for (int k = 0; k < 3; ++k) x[static_cast<std::size_t>(k)].push_back(v[k]);
  }
  std::complex<double> phasor(int phase, double t0_s, double step_s, double f_hz) const {
    return emt::fundamental_phasor(x[static_cast<std::size_t>(phase)], t0_s, step_s, f_hz);
  }
};

inline emt::Vec<3> node_voltages(const emt::Simulation& sim, const emt::Nodes<3>& n) {
  return {sim.node_voltage_v(n[0]), sim.node_voltage_v(n[1]), sim.node_voltage_v(n[2])};
}

/// Fundamental three-phase complex power 1/2 sum V I* from peak phasors.
inline std::complex<double> fundamental_power(const Waves& v, const Waves& i, double t0, double h, double f) {
  std::complex<double> s = 0.0;
  for (int k = 0; k < 3; ++k) s += 0.5 * v.phasor(k, t0, h, f) * std::conj(i.phasor(k, t0, h, f));
  return s;
}

/// Space-vector magnitude of a three-phase sample, from its definition
/// |v| = sqrt(2/3 (va^2 + vb^2 + vc^2)) for a zero-sequence-free set.
inline double space_vector_magnitude(const emt::Vec<3>& v) {
  const double mean = (v[0] + v[1] + v[2]) / 3.0;
  double s = 0.0;
  for (int k = 0; k < 3; ++k) s += (v[k] - mean) * (v[k] - mean);
  return std::sqrt(2.0 / 3.0 * s);
}

}  // namespace nmg::inverter::test
