// The assembled EMT circuit as plain data: every node-phase and every branch with its R, L, C
// (SI units, whole elements). It is what build_emt_circuit turns into emt components, what
// export-network writes as JSON (docs/network_json.md) and what read_network_json gives back,
// so one structure carries the circuit between the network model, the EMT engine and any
// other solver. Node ids are the EMT node indices; emt::kGround (-1) is the reference.
#pragma once

#include <Eigen/Dense>

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/transformer.hpp"

namespace nmg::feeder {

using emt::NodeIndex;

// One node: phase (conductor) `phase` of `bus`, named "bus.phase" as in OpenDSS.
struct NodeSpec {
  std::string bus;
  int phase = 0;
  double base_ln_v = 0.0;  // nominal line-to-neutral rms voltage (internal source nodes: the source's)
  std::string name() const { return bus + "." + std::to_string(phase); }
};

// N coupled series R-L branches from[k] -> to[k] with a nodal shunt C split half at each end.
struct LineBranch {
  std::string name;
  std::vector<NodeIndex> from, to;
  Eigen::MatrixXd r_ohm, l_h, c_f;  // whole section, N x N
};

// N poles a[k] - b[k], operated together; a resistance in both states (emt/breaker.hpp).
struct SwitchBranch {
  std::string name;
  std::vector<NodeIndex> a, b;
  bool closed = true;
  double closed_r_ohm = 1e-3;
  double open_r_ohm = 1e6;
};

enum class ShuntKind { load, capacitor };

// Uncoupled branches from[k] -> to[k], each a parallel R || L || C (constant impedance).
struct ShuntBranches {
  std::string name;
  ShuntKind kind = ShuntKind::load;
  std::vector<NodeIndex> from, to;
  std::vector<emt::PhaseImpedance> branches;
};

// A two-winding transformer (per phase one core leg), as the EMT engine takes it.
struct TransformerSpec {
  std::string name;
  emt::TransformerParameters<2> parameters;
};

// The two nodes a leg of a winding lies between (the connection rule of emt/transformer.hpp).
std::pair<NodeIndex, NodeIndex> leg_terminals(const emt::Winding& winding, int phases, int leg);

struct ResistorBranch {
  std::string name;
  NodeIndex a = emt::kGround, b = emt::kGround;
  double r_ohm = 0.0;
};

// Ideal sinusoidal voltage source e_k(t) = Re(E_k exp(j w t)) from neg[k] to pos[k].
struct SourceSpec {
  std::string name;
  std::vector<NodeIndex> pos, neg;
  Eigen::VectorXcd e_peak_v;
};

class CircuitDescription {
 public:
  double frequency_hz = 60.0;
  std::vector<LineBranch> lines;
  std::vector<SwitchBranch> switches;
  std::vector<ShuntBranches> shunts;
  std::vector<TransformerSpec> transformers;
  std::vector<ResistorBranch> resistors;
  std::vector<SourceSpec> sources;

  // Adds a node; throws std::invalid_argument if (bus, phase) exists already.
  NodeIndex add_node(const NodeSpec& node);
  const std::vector<NodeSpec>& nodes() const { return nodes_; }
  std::optional<NodeIndex> find_node(const std::string& bus, int phase) const;
  // Phase 0 is the ground; throws std::out_of_range naming the node if it does not exist.
  NodeIndex node(const std::string& bus, int phase) const;
  // "bus.phase" of a node, "ground" for kGround.
  std::string node_name(NodeIndex n) const;

  const SwitchBranch& switch_named(const std::string& name) const;
  SwitchBranch& switch_named(const std::string& name);

 private:
  std::vector<NodeSpec> nodes_;
  std::map<std::pair<std::string, int>, NodeIndex> index_;
};

}  // namespace nmg::feeder
