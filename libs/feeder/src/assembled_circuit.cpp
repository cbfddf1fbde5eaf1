#include "nmg/feeder/assembled_circuit.hpp"

#include <stdexcept>

namespace nmg::feeder {
namespace {

template <int N>
emt::Nodes<N> fixed(const std::vector<NodeIndex>& nodes) {
  emt::Nodes<N> out{};
  for (int k = 0; k < N; ++k) out[static_cast<std::size_t>(k)] = nodes[static_cast<std::size_t>(k)];
  return out;
}

template <int N>
emt::Mat<N> fixed(const Eigen::MatrixXd& m) {
  return m.topLeftCorner<N, N>();
}

// Calls make<N>() for the element's phase count N in 1..3.
template <class Result, class Make>
Result dispatch_phases(std::size_t phases, const std::string& element, Make&& make) {
  switch (phases) {
    case 1: return make.template operator()<1>();
    case 2: return make.template operator()<2>();
    case 3: return make.template operator()<3>();
    default: throw std::invalid_argument(element + ": " + std::to_string(phases) + " phases (1 to 3 supported)");
  }
}

void require_square(const Eigen::MatrixXd& m, std::size_t n, const std::string& element, const char* what) {
  if (m.rows() != static_cast<Eigen::Index>(n) || m.cols() != static_cast<Eigen::Index>(n)) {
    throw std::invalid_argument(element + ": " + what + " is not " + std::to_string(n) + " x " + std::to_string(n));
  }
}

template <class T>
void require_same_size(const std::vector<T>& a, std::size_t n, const std::string& element, const char* what) {
  if (a.size() != n) throw std::invalid_argument(element + ": " + what + " has the wrong number of entries");
}

class Builder {
 public:
  explicit Builder(AssembledCircuit& out) : out_(out), c_(out.circuit) {}

  void run() {
    for (const NodeSpec& n : out_.description.nodes()) c_.add_node(n.name());
    for (const LineBranch& l : out_.description.lines) out_.lines.push_back(line(l));
    for (const SwitchBranch& s : out_.description.switches) out_.switches.push_back(breaker(s));
    for (const ShuntBranches& s : out_.description.shunts) out_.shunts.push_back(shunt(s));
    for (const TransformerSpec& t : out_.description.transformers)
      out_.transformers.push_back(&c_.add<emt::Transformer<2>>(t.name, t.parameters));
    for (const ResistorBranch& r : out_.description.resistors)
      out_.resistors.push_back(&c_.add<emt::Resistor>(r.name, r.a, r.b, r.r_ohm));
    for (const SourceSpec& s : out_.description.sources) out_.sources.push_back(source(s));
  }

 private:
  LineRef line(const LineBranch& l) {
    const std::size_t n = l.from.size();
    require_same_size(l.to, n, l.name, "to");
    require_square(l.r_ohm, n, l.name, "r_ohm");
    require_square(l.l_h, n, l.name, "l_h");
    require_square(l.c_f, n, l.name, "c_f");
    return dispatch_phases<LineRef>(n, l.name, [&]<int N>() -> LineRef {
      const emt::LineParameters<N> p{fixed<N>(l.r_ohm), fixed<N>(l.l_h), fixed<N>(l.c_f)};
      return &c_.add<emt::LineSection<N>>(l.name, fixed<N>(l.from), fixed<N>(l.to), p);
    });
  }

  BreakerRef breaker(const SwitchBranch& s) {
    require_same_size(s.b, s.a.size(), s.name, "b");
    return dispatch_phases<BreakerRef>(s.a.size(), s.name, [&]<int N>() -> BreakerRef {
      return &c_.add<emt::Breaker<N>>(s.name, fixed<N>(s.a), fixed<N>(s.b), s.closed,
                                      emt::BreakerParameters{s.closed_r_ohm, s.open_r_ohm});
    });
  }

  ShuntRef shunt(const ShuntBranches& s) {
    require_same_size(s.to, s.from.size(), s.name, "to");
    require_same_size(s.branches, s.from.size(), s.name, "branches");
    return dispatch_phases<ShuntRef>(s.from.size(), s.name, [&]<int N>() -> ShuntRef {
      std::array<emt::PhaseImpedance, N> z{};
      for (int k = 0; k < N; ++k) z[static_cast<std::size_t>(k)] = s.branches[static_cast<std::size_t>(k)];
      return &c_.add<emt::ImpedanceLoad<N>>(s.name, emt::BranchTerminals<N>{fixed<N>(s.from), fixed<N>(s.to)}, z);
    });
  }

  SourceRef source(const SourceSpec& s) {
    require_same_size(s.neg, s.pos.size(), s.name, "neg");
    if (s.e_peak_v.size() != static_cast<Eigen::Index>(s.pos.size())) {
      throw std::invalid_argument(s.name + ": e_peak_v has the wrong number of entries");
    }
    return dispatch_phases<SourceRef>(s.pos.size(), s.name, [&]<int N>() -> SourceRef {
      const emt::CVec<N> e = s.e_peak_v.head<N>();
      return &c_.add<emt::SinusoidalVoltageSource<N>>(s.name, fixed<N>(s.pos), fixed<N>(s.neg), e,
                                                      out_.description.frequency_hz);
    });
  }

  AssembledCircuit& out_;
  emt::Circuit& c_;
};

}  // namespace

emt::Switch& AssembledCircuit::switch_named(const std::string& name) const {
  const std::string wanted = name.rfind("line.", 0) == 0 ? network::to_lower(name) : element_name("line", name);
  for (std::size_t k = 0; k < description.switches.size(); ++k) {
    if (description.switches[k].name == wanted) {
      return *std::visit([](auto* b) -> emt::Switch* { return b; }, switches[k]);
    }
  }
  throw std::out_of_range("the circuit has no switch '" + wanted + "'");
}

SourceRef AssembledCircuit::source_named(const std::string& name) const {
  const std::string wanted = network::to_lower(name);
  for (std::size_t k = 0; k < description.sources.size(); ++k)
    if (description.sources[k].name == wanted) return sources[k];
  throw std::out_of_range("the circuit has no source '" + name + "'");
}

AssembledCircuit build_emt_circuit(CircuitDescription description) {
  AssembledCircuit out;
  out.description = std::move(description);
  Builder(out).run();
  return out;
}

AssembledCircuit build_emt_circuit(const network::Network& network, const AssemblyOptions& options) {
  return build_emt_circuit(describe_network(network, options));
}

}  // namespace nmg::feeder
