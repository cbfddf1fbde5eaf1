#include "nmg/emt_plant/short_circuit.hpp"

#include <algorithm>
#include <cmath>

#include "nmg/emt/simulation.hpp"

namespace nmg::emt_plant {
namespace {

emt::BreakerParameters path_resistance(double r_ohm) {
  emt::BreakerParameters p;
  p.closed_r_ohm = std::max(r_ohm, kBoltedFaultOhm);
  return p;
}

std::int64_t first_step_at_or_after(std::int64_t t_ns, std::int64_t step_ns) { return (t_ns + step_ns - 1) / step_ns; }

}  // namespace

ShortCircuits::ShortCircuits(feeder::AssembledCircuit& circuit, const std::vector<ShortCircuit>& shorts,
                             std::int64_t step_ns) {
  for (std::size_t k = 0; k < shorts.size(); ++k) {
    const ShortCircuit& s = shorts[k];
    const std::string name = "short" + std::to_string(k + 1) + "." + s.bus;
    if (!(s.r_ohm >= 0.0) || !(s.r_ground_ohm >= 0.0))
      throw ShortCircuitError(k, "short at bus " + s.bus + ": a fault resistance must be 0 or more");
    if (!(s.on_ns >= 0 && s.off_ns > s.on_ns))
      throw ShortCircuitError(k, "short at bus " + s.bus + ": must be cleared after it is applied");
    if (std::count(s.phases.begin(), s.phases.end(), true) + (s.grounded ? 1 : 0) < 2)
      throw ShortCircuitError(k, "short at bus " + s.bus + ": needs two phases, or a phase and ground");
    const auto has_phase = [&](int phase) { return circuit.description.find_node(s.bus, phase).has_value(); };
    if (!has_phase(1) && !has_phase(2) && !has_phase(3))
      throw ShortCircuitError(k, "bus '" + s.bus + "' is not in the feeder");
    Paths p;
    const emt::NodeIndex point = circuit.circuit.add_node(name + ".point");
    for (int phase = 1; phase <= 3; ++phase) {
      if (!s.phases[static_cast<std::size_t>(phase - 1)]) continue;
      const std::optional<emt::NodeIndex> node = circuit.description.find_node(s.bus, phase);
      if (!node)
        throw ShortCircuitError(k, "bus " + s.bus + " has no phase " + std::string(1, "abc"[phase - 1]) +
                                       " in the feeder");
      p.phase[static_cast<std::size_t>(phase - 1)] = &circuit.circuit.add<emt::Breaker<1>>(
          name + "." + std::to_string(phase), emt::Nodes<1>{*node}, emt::Nodes<1>{point}, false,
          path_resistance(s.r_ohm));
    }
    if (s.grounded) {
      p.ground = &circuit.circuit.add<emt::Breaker<1>>(name + ".ground", emt::Nodes<1>{point},
                                                       emt::Nodes<1>{emt::kGround}, false,
                                                       path_resistance(s.r_ground_ohm));
    }
    paths_.push_back(p);
    switchings_.push_back({first_step_at_or_after(s.on_ns, step_ns), k, true});
    switchings_.push_back({first_step_at_or_after(s.off_ns, step_ns), k, false});
  }
  std::stable_sort(switchings_.begin(), switchings_.end(),
                   [](const Switching& a, const Switching& b) { return a.step < b.step; });
}

void ShortCircuits::apply_due(emt::Simulation& simulation) {
  while (next_ < switchings_.size() && switchings_[next_].step <= simulation.step_index()) {
    const Switching& s = switchings_[next_++];
    Paths& p = paths_[s.index];
    for (emt::Breaker<1>* path : p.phase)
      if (path) simulation.set_switch(*path, s.close);
    if (p.ground) simulation.set_switch(*p.ground, s.close);
  }
}

std::array<double, 3> ShortCircuits::current_a(std::size_t k) const {
  std::array<double, 3> out{};
  for (std::size_t ph = 0; ph < 3; ++ph)
    if (const emt::Breaker<1>* path = paths_.at(k).phase[ph]) out[ph] = path->current_a()[0];
  return out;
}

bool ShortCircuits::active(std::size_t k) const {
  const Paths& p = paths_.at(k);
  for (const emt::Breaker<1>* path : p.phase)
    if (path) return path->closed();
  return false;
}

}  // namespace nmg::emt_plant
