#include "nmg/emt/circuit.hpp"

#include <stdexcept>

namespace nmg::emt {

NodeIndex Circuit::add_node(std::string name) {
  node_names_.push_back(std::move(name));
  return static_cast<NodeIndex>(node_names_.size() - 1);
}

Nodes<3> Circuit::add_three_phase_bus(const std::string& name) {
  return {add_node(name + ".1"), add_node(name + ".2"), add_node(name + ".3")};
}

const std::string& Circuit::node_name(NodeIndex n) const {
  if (n < 0 || n >= node_count()) throw std::out_of_range("Circuit::node_name: no node " + std::to_string(n));
  return node_names_[static_cast<std::size_t>(n)];
}

}  // namespace nmg::emt
