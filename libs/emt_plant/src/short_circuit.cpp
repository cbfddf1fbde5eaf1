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
                             const std::vector<std::string>& fault_points, std::int64_t step_ns)
    : scheduled_(shorts.size()), step_ns_(step_ns) {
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
    p.used = s.phases;
    p.ground_used = s.grounded;
    paths_.push_back(p);
    switchings_.push_back({first_step_at_or_after(s.on_ns, step_ns), k, true});
    switchings_.push_back({first_step_at_or_after(s.off_ns, step_ns), k, false});
  }
  std::stable_sort(switchings_.begin(), switchings_.end(),
                   [](const Switching& a, const Switching& b) { return a.step < b.step; });
  // A fault point: a path from every phase the bus has, and to ground, all open until a request.
  for (std::size_t k = 0; k < fault_points.size(); ++k) {
    const std::string& bus = fault_points[k];
    const std::string name = "fault_point" + std::to_string(k + 1) + "." + bus;
    Paths p;
    const emt::NodeIndex point = circuit.circuit.add_node(name + ".point");
    for (int phase = 1; phase <= 3; ++phase) {
      const std::optional<emt::NodeIndex> node = circuit.description.find_node(bus, phase);
      if (!node) continue;
      p.phase[static_cast<std::size_t>(phase - 1)] = &circuit.circuit.add<emt::Breaker<1>>(
          name + "." + std::to_string(phase), emt::Nodes<1>{*node}, emt::Nodes<1>{point}, false,
          path_resistance(0.0));
    }
    if (std::all_of(p.phase.begin(), p.phase.end(), [](const auto* path) { return path == nullptr; }))
      throw FaultPointError(k, "bus '" + bus + "' is not in the feeder");
    p.ground = &circuit.circuit.add<emt::Breaker<1>>(name + ".ground", emt::Nodes<1>{point},
                                                     emt::Nodes<1>{emt::kGround}, false, path_resistance(0.0));
    paths_.push_back(p);
  }
  on_demand_.resize(fault_points.size());
}

std::string ShortCircuits::start_on_demand(std::size_t point, const ShortCircuit& request) {
  OnDemand& d = on_demand_.at(point);
  Paths& p = paths_.at(scheduled_ + point);
  const std::string where = "bus " + request.bus;
  if (d.on_step >= 0) return where + " already has an on-demand short that has not cleared";
  for (std::size_t ph = 0; ph < 3; ++ph)
    if (request.phases[ph] && !p.phase[ph]) return where + " has no phase " + std::string(1, "abc"[ph]) + " in the feeder";
  if (std::count(request.phases.begin(), request.phases.end(), true) + (request.grounded ? 1 : 0) < 2)
    return where + ": needs two phases, or a phase and ground";
  if (!(request.r_ohm >= 0.0) || !(request.r_ground_ohm >= 0.0)) return where + ": a fault resistance must be 0 or more";
  if (!(request.on_ns >= 0 && request.off_ns > request.on_ns)) return where + ": must be cleared after it is applied";
  // Open now (not busy), so the new resistances take effect at the closing's restamp.
  for (std::size_t ph = 0; ph < 3; ++ph)
    if (p.phase[ph]) p.phase[ph]->set_closed_r_ohm(path_resistance(request.r_ohm).closed_r_ohm);
  p.ground->set_closed_r_ohm(path_resistance(request.r_ground_ohm).closed_r_ohm);
  p.used = request.phases;
  p.ground_used = request.grounded;
  d.on_step = first_step_at_or_after(request.on_ns, step_ns_);
  d.off_step = first_step_at_or_after(request.off_ns, step_ns_);
  return "";
}

void ShortCircuits::set_paths(emt::Simulation& simulation, Paths& p, bool close) {
  for (std::size_t ph = 0; ph < 3; ++ph)
    if (p.phase[ph] && p.used[ph]) simulation.set_switch(*p.phase[ph], close);
  if (p.ground && p.ground_used) simulation.set_switch(*p.ground, close);
}

void ShortCircuits::apply_due(emt::Simulation& simulation) {
  while (next_ < switchings_.size() && switchings_[next_].step <= simulation.step_index()) {
    const Switching& s = switchings_[next_++];
    set_paths(simulation, paths_[s.index], s.close);
  }
  for (std::size_t k = 0; k < on_demand_.size(); ++k) {
    OnDemand& d = on_demand_[k];
    if (d.on_step < 0) continue;
    Paths& p = paths_[scheduled_ + k];
    if (simulation.step_index() >= d.off_step) {
      set_paths(simulation, p, false);
      d = OnDemand{};
    } else if (simulation.step_index() >= d.on_step) {
      set_paths(simulation, p, true);  // a repeat is no restamp (Switch::set_closed)
    }
  }
}

std::array<double, 3> ShortCircuits::current_a(std::size_t k) const {
  std::array<double, 3> out{};
  const Paths& p = paths_.at(k);
  for (std::size_t ph = 0; ph < 3; ++ph)
    if (p.phase[ph] && p.used[ph]) out[ph] = p.phase[ph]->current_a()[0];
  return out;
}

bool ShortCircuits::active(std::size_t k) const {
  const Paths& p = paths_.at(k);
  for (std::size_t ph = 0; ph < 3; ++ph)
    if (p.phase[ph] && p.used[ph]) return p.phase[ph]->closed();
  return false;
}

}  // namespace nmg::emt_plant
