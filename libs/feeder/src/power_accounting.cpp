#include "nmg/feeder/power_accounting.hpp"

#include <stdexcept>

namespace nmg::feeder {
namespace {

double voltage(const emt::Simulation& sim, NodeIndex n) { return n == emt::kGround ? 0.0 : sim.node_voltage_v(n); }

// Sum over branches of (v(a_k) - v(b_k)) i_k.
template <int N>
double branch_power(const emt::Simulation& sim, const std::vector<NodeIndex>& a, const std::vector<NodeIndex>& b,
                    const emt::Vec<N>& i) {
  double p = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k)
    p += (voltage(sim, a[k]) - voltage(sim, b[k])) * i[static_cast<int>(k)];
  return p;
}

template <int N>
double terminal_power(const emt::Simulation& sim, const std::vector<NodeIndex>& nodes, const emt::Vec<N>& i_in) {
  double p = 0.0;
  for (std::size_t k = 0; k < static_cast<std::size_t>(N); ++k) p += voltage(sim, nodes[k]) * i_in[static_cast<int>(k)];
  return p;
}

}  // namespace

PowerBreakdown& PowerBreakdown::operator+=(const PowerBreakdown& o) {
  sources_w += o.sources_w;
  loads_w += o.loads_w;
  capacitors_w += o.capacitors_w;
  lines_w += o.lines_w;
  switches_w += o.switches_w;
  transformers_w += o.transformers_w;
  resistors_w += o.resistors_w;
  return *this;
}

PowerBreakdown PowerBreakdown::operator*(double factor) const {
  return {sources_w * factor,  loads_w * factor,        capacitors_w * factor, lines_w * factor,
          switches_w * factor, transformers_w * factor, resistors_w * factor};
}

PowerBreakdown instantaneous_power(const AssembledCircuit& c, const emt::Simulation& sim) {
  const CircuitDescription& d = c.description;
  PowerBreakdown p;
  for (std::size_t k = 0; k < d.sources.size(); ++k) {
    p.sources_w += std::visit(
        [&](auto* s) { return s->current_a().dot(s->voltage_v()); }, c.sources[k]);
  }
  for (std::size_t k = 0; k < d.shunts.size(); ++k) {
    const double w = std::visit(
        [&](auto* s) { return s->current_a().dot(s->voltage_v()); }, c.shunts[k]);
    (d.shunts[k].kind == ShuntKind::load ? p.loads_w : p.capacitors_w) += w;
  }
  for (std::size_t k = 0; k < d.lines.size(); ++k) {
    p.lines_w += std::visit(
        [&]<int N>(emt::LineSection<N>* l) {
          return terminal_power<N>(sim, d.lines[k].from, l->from_current_a()) +
                 terminal_power<N>(sim, d.lines[k].to, l->to_current_a());
        },
        c.lines[k]);
  }
  for (std::size_t k = 0; k < d.switches.size(); ++k) {
    p.switches_w += std::visit(
        [&]<int N>(emt::Breaker<N>* b) { return branch_power<N>(sim, d.switches[k].a, d.switches[k].b, b->current_a()); },
        c.switches[k]);
  }
  for (std::size_t k = 0; k < d.transformers.size(); ++k) {
    const emt::TransformerParameters<2>& tp = d.transformers[k].parameters;
    for (int leg = 0; leg < tp.phases; ++leg) {
      const emt::Vec<2> i = c.transformers[k]->winding_current_a(leg);
      for (std::size_t w = 0; w < 2; ++w) {
        const auto [a, b] = leg_terminals(tp.windings[w], tp.phases, leg);
        p.transformers_w += (voltage(sim, a) - voltage(sim, b)) * i[static_cast<int>(w)];
      }
    }
  }
  for (std::size_t k = 0; k < d.resistors.size(); ++k) {
    const ResistorBranch& r = d.resistors[k];
    p.resistors_w += (voltage(sim, r.a) - voltage(sim, r.b)) * c.resistors[k]->current_a();
  }
  return p;
}

PowerBreakdown average_power(const AssembledCircuit& circuit, emt::Simulation& sim, int steps) {
  if (steps <= 0) throw std::invalid_argument("average_power: steps must be > 0");
  PowerBreakdown sum;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    sum += instantaneous_power(circuit, sim);
  }
  return sum * (1.0 / steps);
}

}  // namespace nmg::feeder
