#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "network_json_names.hpp"
#include "nmg/feeder/network_json.hpp"

namespace nmg::feeder {
namespace {

using nlohmann::json;

// A JSON value with the path that leads to it, for error messages.
class Node {
 public:
  Node(const json& value, std::string path) : v_(value), path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& problem) const {
    throw NetworkJsonError("network JSON " + (path_.empty() ? "/" : path_) + ": " + problem);
  }
  Node operator[](const char* key) const {
    if (!v_.is_object()) fail("expected an object");
    const auto it = v_.find(key);
    if (it == v_.end()) fail(std::string("missing \"") + key + "\"");
    return {*it, path_ + "/" + key};
  }
  Node operator[](std::size_t k) const { return {v_.at(k), path_ + "/" + std::to_string(k)}; }
  std::size_t size() const {
    if (!v_.is_array()) fail("expected an array");
    return v_.size();
  }
  double number() const {
    if (!v_.is_number()) fail("expected a number");
    return v_.get<double>();
  }
  // null reads as infinity (an absent R or L).
  double number_or_infinity() const { return v_.is_null() ? std::numeric_limits<double>::infinity() : number(); }
  int integer() const {
    if (!v_.is_number_integer()) fail("expected an integer");
    return v_.get<int>();
  }
  bool boolean() const {
    if (!v_.is_boolean()) fail("expected true or false");
    return v_.get<bool>();
  }
  std::string text() const {
    if (!v_.is_string()) fail("expected a string");
    return v_.get<std::string>();
  }
  const std::string& path() const { return path_; }

 private:
  const json& v_;
  std::string path_;
};

template <class Table>
auto enum_value(const Table& table, const Node& n) {
  const std::string name = n.text();
  for (const auto& [value, spelling] : table)
    if (spelling == name) return value;
  n.fail("unknown value \"" + name + "\"");
}

class Reader {
 public:
  CircuitDescription run(const json& doc) {
    const Node root(doc, "");
    if (root["format"].text() != json_names::kFormat) root["format"].fail("expected \"nmg-network\"");
    if (root["version"].integer() != kNetworkJsonVersion) root["version"].fail("unsupported version");
    out_.frequency_hz = positive(root["frequency_hz"]);
    read_nodes(root["nodes"]);
    for_each(root["lines"], [&](const Node& l) {
      const std::vector<NodeIndex> from = nodes(l["from"]);
      out_.lines.push_back({name(l), from, nodes(l["to"], from.size()), matrix(l["r_ohm"], from.size()),
                            matrix(l["l_h"], from.size()), matrix(l["c_f"], from.size())});
    });
    for_each(root["switches"], [&](const Node& s) {
      const std::vector<NodeIndex> a = nodes(s["a"]);
      out_.switches.push_back({name(s), a, nodes(s["b"], a.size()), s["closed"].boolean(), positive(s["closed_r_ohm"]),
                               positive(s["open_r_ohm"])});
    });
    for_each(root["shunts"], [&](const Node& s) { out_.shunts.push_back(shunt(s)); });
    for_each(root["transformers"], [&](const Node& t) { out_.transformers.push_back(transformer(t)); });
    for_each(root["resistors"], [&](const Node& r) {
      out_.resistors.push_back({name(r), node(r["a"]), node(r["b"]), positive(r["r_ohm"])});
    });
    for_each(root["sources"], [&](const Node& s) { out_.sources.push_back(source(s)); });
    return std::move(out_);
  }

 private:
  template <class F>
  static void for_each(const Node& array, F&& f) {
    for (std::size_t k = 0; k < array.size(); ++k) f(array[k]);
  }
  static std::string name(const Node& element) { return element["name"].text(); }
  static double positive(const Node& n) {
    const double v = n.number();
    if (!(v > 0.0)) n.fail("must be > 0");
    return v;
  }

  void read_nodes(const Node& list) {
    for_each(list, [&](const Node& n) {
      const NodeSpec spec{n["bus"].text(), n["phase"].integer(), n["base_ln_v"].number()};
      if (spec.phase <= 0) n["phase"].fail("must be >= 1 (0 is the ground)");
      if (n["name"].text() != spec.name()) n["name"].fail("must be \"" + spec.name() + "\" (bus.phase)");
      if (by_name_.count(spec.name()) > 0) n.fail("node " + spec.name() + " is defined twice");
      by_name_[spec.name()] = out_.add_node(spec);
    });
  }

  NodeIndex node(const Node& n) const {
    const std::string name = n.text();
    if (name == json_names::kGround) return emt::kGround;
    const auto it = by_name_.find(name);
    if (it == by_name_.end()) n.fail("node \"" + name + "\" is not in /nodes");
    return it->second;
  }
  std::vector<NodeIndex> nodes(const Node& list, std::size_t expected = 0) const {
    if (list.size() == 0 || list.size() > 3) list.fail("expected 1 to 3 nodes");
    if (expected != 0 && list.size() != expected) list.fail("expected " + std::to_string(expected) + " nodes");
    std::vector<NodeIndex> out;
    for (std::size_t k = 0; k < list.size(); ++k) out.push_back(node(list[k]));
    return out;
  }

  static Eigen::MatrixXd matrix(const Node& rows, std::size_t n) {
    const auto size = static_cast<Eigen::Index>(n);
    Eigen::MatrixXd m(size, size);
    if (rows.size() != n) rows.fail("expected a " + std::to_string(n) + " x " + std::to_string(n) + " matrix");
    for (std::size_t i = 0; i < n; ++i) {
      if (rows[i].size() != n) rows[i].fail("expected a row of " + std::to_string(n) + " numbers");
      for (std::size_t j = 0; j < n; ++j) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j].number();
    }
    return m;
  }

  ShuntBranches shunt(const Node& s) const {
    ShuntBranches out{name(s), enum_value(json_names::kShuntKinds, s["kind"]), nodes(s["from"]), {}, {}};
    const std::size_t n = out.from.size();
    out.to = nodes(s["to"], n);
    const Node r = s["r_ohm"], l = s["l_h"], c = s["c_f"];
    for (const Node& list : {r, l, c})
      if (list.size() != n) list.fail("expected " + std::to_string(n) + " values");
    for (std::size_t k = 0; k < n; ++k) out.branches.push_back({r[k].number_or_infinity(), l[k].number_or_infinity(), c[k].number()});
    return out;
  }

  TransformerSpec transformer(const Node& t) const {
    TransformerSpec out{name(t), {}};
    emt::TransformerParameters<2>& p = out.parameters;
    p.phases = t["phases"].integer();
    if (p.phases != 1 && p.phases != 3) t["phases"].fail("must be 1 or 3");
    p.rated_va = positive(t["rated_va"]);
    p.frequency_hz = out_.frequency_hz;
    const Node x = t["x_pu"];
    if (x.size() != 1) x.fail("a two-winding transformer has one value, x12");
    p.x_pu = {positive(x[std::size_t{0}])};
    p.x_magnetizing_pu = t["x_magnetizing_pu"].number();
    p.r_core_pu = t["r_core_pu"].number();
    const Node windings = t["windings"];
    if (windings.size() != 2) windings.fail("expected two windings");
    for (std::size_t k = 0; k < 2; ++k) {
      const Node w = windings[k];
      emt::Winding& ew = p.windings[k];
      ew.connection = enum_value(json_names::kConnections, w["connection"]);
      const std::vector<NodeIndex> n = nodes(w["nodes"], static_cast<std::size_t>(p.phases));
      for (std::size_t c = 0; c < n.size(); ++c) ew.nodes[c] = n[c];
      ew.neutral = node(w["neutral"]);
      ew.rated_v = positive(w["rated_v"]);
      ew.tap = positive(w["tap"]);
      ew.r_pu = w["r_pu"].number();
    }
    // "legs" is derived from the parameters, for other solvers: not read back.
    return out;
  }

  SourceSpec source(const Node& s) const {
    SourceSpec out{name(s), nodes(s["pos"]), {}, {}};
    const std::size_t n = out.pos.size();
    out.neg = nodes(s["neg"], n);
    const Node e = s["e_peak_v"];
    if (e.size() != n) e.fail("expected " + std::to_string(n) + " phasors [re, im]");
    out.e_peak_v.resize(static_cast<Eigen::Index>(n));
    for (std::size_t k = 0; k < n; ++k) {
      if (e[k].size() != 2) e[k].fail("expected [re, im]");
      out.e_peak_v(static_cast<Eigen::Index>(k)) = {e[k][std::size_t{0}].number(), e[k][std::size_t{1}].number()};
    }
    return out;
  }

  CircuitDescription out_;
  std::map<std::string, NodeIndex> by_name_;
};

}  // namespace

CircuitDescription read_network_json(std::istream& in) {
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw NetworkJsonError(std::string("network JSON: not valid JSON: ") + e.what());
  }
  return Reader().run(doc);
}

CircuitDescription read_network_json(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  try {
    return read_network_json(in);
  } catch (const NetworkJsonError& e) {
    throw NetworkJsonError(file.string() + ": " + e.what());
  }
}

}  // namespace nmg::feeder
