// The EMT circuit of a network, built from its description, with handles to its parts.
//
//   AssembledCircuit a = build_emt_circuit(network, options);
//   emt::Simulation sim(std::move(a.circuit), {.step_s = 20e-6});   // handles stay valid
//   sim.set_switch(a.switch_named("sw2"), true);
//   double v = sim.node_voltage_v(a.node("13", 1));
//
// The handles point into components that the circuit owns; after `circuit` is moved into a
// Simulation they live as long as that Simulation.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "nmg/emt/basic_elements.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/circuit.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"
#include "nmg/emt/transformer.hpp"
#include "nmg/feeder/circuit_description.hpp"
#include "nmg/feeder/describe_network.hpp"

namespace nmg::feeder {

// A pointer to a component of 1, 2 or 3 phases.
template <template <int> class T>
using AnyPhases = std::variant<T<1>*, T<2>*, T<3>*>;

using LineRef = AnyPhases<emt::LineSection>;
using BreakerRef = AnyPhases<emt::Breaker>;
using ShuntRef = AnyPhases<emt::ImpedanceLoad>;
using SourceRef = AnyPhases<emt::SinusoidalVoltageSource>;

struct AssembledCircuit {
  emt::Circuit circuit;
  CircuitDescription description;
  // One handle per element of the description, in its order.
  std::vector<LineRef> lines;
  std::vector<BreakerRef> switches;
  std::vector<ShuntRef> shunts;
  std::vector<emt::Transformer<2>*> transformers;
  std::vector<emt::Resistor*> resistors;
  std::vector<SourceRef> sources;

  NodeIndex node(const std::string& bus, int phase) const { return description.node(bus, phase); }
  // "sw2" or "line.sw2"; throws std::out_of_range if there is no such switch.
  emt::Switch& switch_named(const std::string& name) const;
  // "vsource.source"; throws std::out_of_range.
  SourceRef source_named(const std::string& name) const;
};

// Throws std::invalid_argument (from the components) for a bad parameter, naming the element.
AssembledCircuit build_emt_circuit(CircuitDescription description);
AssembledCircuit build_emt_circuit(const network::Network& network, const AssemblyOptions& options = {});

}  // namespace nmg::feeder
