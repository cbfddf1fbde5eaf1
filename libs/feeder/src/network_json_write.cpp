#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "network_json_names.hpp"
#include "nmg/emt/transformer.hpp"
#include "nmg/feeder/network_json.hpp"

namespace nmg::feeder {
namespace {

using nlohmann::json;

template <class Table, class Key>
std::string_view spelling(const Table& table, Key key) {
  for (const auto& [k, name] : table)
    if (k == key) return name;
  return "?";
}

json matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(std::move(row));
  }
  return rows;
}

// An absent element (infinite R or L) is null: JSON has no infinity.
json finite_or_null(double value) { return std::isinf(value) ? json(nullptr) : json(value); }

class Writer {
 public:
  explicit Writer(const CircuitDescription& c) : c_(c) {}

  json run() const {
    json doc{{"format", json_names::kFormat},
             {"version", kNetworkJsonVersion},
             {"frequency_hz", c_.frequency_hz},
             {"ground", json_names::kGround}};
    json& nodes = doc["nodes"] = json::array();
    for (const NodeSpec& n : c_.nodes()) {
      nodes.push_back({{"name", n.name()}, {"bus", n.bus}, {"phase", n.phase}, {"base_ln_v", n.base_ln_v}});
    }
    json& lines = doc["lines"] = json::array();
    for (const LineBranch& l : c_.lines) {
      lines.push_back({{"name", l.name}, {"from", names(l.from)}, {"to", names(l.to)}, {"r_ohm", matrix(l.r_ohm)},
                       {"l_h", matrix(l.l_h)}, {"c_f", matrix(l.c_f)}});
    }
    json& switches = doc["switches"] = json::array();
    for (const SwitchBranch& s : c_.switches) {
      switches.push_back({{"name", s.name}, {"a", names(s.a)}, {"b", names(s.b)}, {"closed", s.closed},
                          {"closed_r_ohm", s.closed_r_ohm}, {"open_r_ohm", s.open_r_ohm}});
    }
    json& shunts = doc["shunts"] = json::array();
    for (const ShuntBranches& s : c_.shunts) shunts.push_back(shunt(s));
    json& transformers = doc["transformers"] = json::array();
    for (const TransformerSpec& t : c_.transformers) transformers.push_back(transformer(t));
    json& resistors = doc["resistors"] = json::array();
    for (const ResistorBranch& r : c_.resistors) {
      resistors.push_back({{"name", r.name}, {"a", c_.node_name(r.a)}, {"b", c_.node_name(r.b)}, {"r_ohm", r.r_ohm}});
    }
    json& sources = doc["sources"] = json::array();
    for (const SourceSpec& s : c_.sources) {
      json e = json::array();
      for (Eigen::Index k = 0; k < s.e_peak_v.size(); ++k) e.push_back({s.e_peak_v(k).real(), s.e_peak_v(k).imag()});
      sources.push_back({{"name", s.name}, {"pos", names(s.pos)}, {"neg", names(s.neg)}, {"e_peak_v", std::move(e)}});
    }
    return doc;
  }

 private:
  json names(const std::vector<NodeIndex>& nodes) const {
    json out = json::array();
    for (NodeIndex n : nodes) out.push_back(c_.node_name(n));
    return out;
  }

  json shunt(const ShuntBranches& s) const {
    json r = json::array(), l = json::array(), c = json::array();
    for (const emt::PhaseImpedance& z : s.branches) {
      r.push_back(finite_or_null(z.r_ohm));
      l.push_back(finite_or_null(z.l_h));
      c.push_back(z.c_f);
    }
    return {{"name", s.name}, {"kind", spelling(json_names::kShuntKinds, s.kind)}, {"from", names(s.from)},
            {"to", names(s.to)}, {"r_ohm", r}, {"l_h", l}, {"c_f", c}};
  }

  // The parameters (what the EMT engine takes) and, derived from them, each leg as coupled
  // branches: winding resistances and the inverse inductance matrix Gamma, which exists even
  // without a magnetizing branch, where the inductance matrix does not.
  json transformer(const TransformerSpec& t) const {
    const emt::TransformerParameters<2>& p = t.parameters;
    json windings = json::array();
    for (const emt::Winding& w : p.windings) {
      const bool single = p.phases == 1;
      json nodes = single ? json::array({c_.node_name(w.nodes[0])})
                          : json::array({c_.node_name(w.nodes[0]), c_.node_name(w.nodes[1]), c_.node_name(w.nodes[2])});
      windings.push_back({{"connection", spelling(json_names::kConnections, w.connection)},
                          {"nodes", std::move(nodes)},
                          {"neutral", c_.node_name(w.neutral)},
                          {"rated_v", w.rated_v},
                          {"tap", w.tap},
                          {"r_pu", w.r_pu}});
    }
    const Eigen::Matrix2d gamma = emt::Transformer<2>(t.name, p).gamma_per_h();
    json legs = json::array();
    for (int leg = 0; leg < p.phases; ++leg) {
      json ends = json::array(), r = json::array();
      for (const emt::Winding& w : p.windings) {
        const auto [a, b] = leg_terminals(w, p.phases, leg);
        ends.push_back({c_.node_name(a), c_.node_name(b)});
        // Per-leg winding voltage at its tap (line-to-neutral for a three-phase wye, else the
        // rating): OpenDSS refers the per-unit impedances to each winding's tapped voltage.
        const double v = (p.phases == 3 && w.connection == emt::WindingConnection::wye ? w.rated_v / std::sqrt(3.0) : w.rated_v) * w.tap;
        r.push_back(w.r_pu * v * v / (p.rated_va / p.phases));
      }
      legs.push_back({{"windings", std::move(ends)}, {"r_ohm", std::move(r)}, {"gamma_per_h", matrix(gamma)}});
    }
    return {{"name", t.name},
            {"phases", p.phases},
            {"rated_va", p.rated_va},
            {"x_pu", json::array({p.x_pu[0]})},
            {"x_magnetizing_pu", p.x_magnetizing_pu},
            {"r_core_pu", p.r_core_pu},
            {"windings", windings},
            {"legs", legs}};
  }

  const CircuitDescription& c_;
};

}  // namespace

void write_network_json(const CircuitDescription& circuit, std::ostream& out) {
  out << Writer(circuit).run().dump(1) << '\n';
}

void write_network_json(const CircuitDescription& circuit, const std::filesystem::path& file) {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  write_network_json(circuit, out);
  if (!out) throw std::runtime_error("error while writing " + file.string());
}

}  // namespace nmg::feeder
