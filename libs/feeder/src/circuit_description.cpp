#include "nmg/feeder/circuit_description.hpp"

#include <stdexcept>

namespace nmg::feeder {

std::pair<NodeIndex, NodeIndex> leg_terminals(const emt::Winding& winding, int phases, int leg) {
  const auto l = static_cast<std::size_t>(leg);
  if (phases == 1 || winding.connection == emt::WindingConnection::wye) return {winding.nodes[l], winding.neutral};
  const std::size_t other = winding.connection == emt::WindingConnection::delta_ab ? (l + 1) % 3 : (l + 2) % 3;
  return {winding.nodes[l], winding.nodes[other]};
}

NodeIndex CircuitDescription::add_node(const NodeSpec& node) {
  const auto id = static_cast<NodeIndex>(nodes_.size());
  if (!index_.emplace(std::make_pair(node.bus, node.phase), id).second) {
    throw std::invalid_argument("node " + node.name() + " is defined twice");
  }
  nodes_.push_back(node);
  return id;
}

std::optional<NodeIndex> CircuitDescription::find_node(const std::string& bus, int phase) const {
  if (phase == 0) return emt::kGround;
  const auto it = index_.find({bus, phase});
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

NodeIndex CircuitDescription::node(const std::string& bus, int phase) const {
  const std::optional<NodeIndex> n = find_node(bus, phase);
  if (!n) throw std::out_of_range("the circuit has no node " + bus + "." + std::to_string(phase));
  return *n;
}

std::string CircuitDescription::node_name(NodeIndex n) const {
  if (n == emt::kGround) return "ground";
  if (n < 0 || n >= static_cast<NodeIndex>(nodes_.size())) return "node #" + std::to_string(n);
  return nodes_[static_cast<std::size_t>(n)].name();
}

const SwitchBranch& CircuitDescription::switch_named(const std::string& name) const {
  for (const SwitchBranch& s : switches)
    if (s.name == name) return s;
  throw std::out_of_range("the circuit has no switch '" + name + "'");
}

SwitchBranch& CircuitDescription::switch_named(const std::string& name) {
  return const_cast<SwitchBranch&>(std::as_const(*this).switch_named(name));
}

}  // namespace nmg::feeder
