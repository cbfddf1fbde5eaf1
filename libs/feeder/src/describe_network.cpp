#include "nmg/feeder/describe_network.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <stdexcept>

#include "nmg/network/transformer_conventions.hpp"

namespace nmg::feeder {
namespace {

using network::Connection;

const double kSqrt2 = std::numbers::sqrt2;
const double kSqrt3 = std::sqrt(3.0);

[[noreturn]] void fail(const std::string& element, const std::string& problem) {
  throw std::invalid_argument(element + ": " + problem);
}

class Describer {
 public:
  Describer(const network::Network& net, const AssemblyOptions& options) : net_(net), options_(options) {
    omega_ = 2.0 * std::numbers::pi * net.base_frequency_hz;
    out_.frequency_hz = net.base_frequency_hz;
    for (const std::string& s : options.open_switches) held_open_.insert(network::to_lower(s));
  }

  CircuitDescription run() {
    add_bus_nodes();
    if (options_.include_sources) add_sources();
    add_lines();
    add_loads();
    add_capacitors();
    add_transformers();
    if (!held_open_.empty()) fail("line." + *held_open_.begin(), "asked to hold open, but it is not a switch line of the network");
    return std::move(out_);
  }

 private:
  void add_bus_nodes() {
    for (const network::Bus& bus : net_.buses)
      for (int node : bus.nodes) out_.add_node({bus.name, node, bus.base_kv_ll * 1e3 / kSqrt3});
  }

  NodeIndex node(const std::string& element, const std::string& bus, int phase) const {
    const std::optional<NodeIndex> n = out_.find_node(bus, phase);
    if (!n) fail(element, "bus " + bus + " has no node " + std::to_string(phase));
    return *n;
  }
  std::vector<NodeIndex> nodes(const std::string& element, const network::Terminal& t) const {
    std::vector<NodeIndex> out;
    for (int phase : t.nodes) out.push_back(node(element, t.bus, phase));
    return out;
  }

  // Ideal source on internal nodes "vsource.<name>.k", then its impedance as a coupled R-L.
  void add_sources() {
    for (const network::VoltageSource& s : net_.sources) {
      const std::string name = element_name("vsource", s.name);
      const auto n = static_cast<int>(s.terminal.nodes.size());
      if (s.z_ohm.rows() != n || s.z_ohm.cols() != n) fail(name, "impedance matrix is not phases x phases");
      // OpenDSS: base kV line-to-line, except a 1-phase source whose kV is line-to-neutral.
      const double base_ln_v = s.base_kv_ll * 1e3 / (n == 1 ? 1.0 : kSqrt3);
      const double e_rms_v = s.pu * base_ln_v;
      SourceSpec src{name, {}, std::vector<NodeIndex>(static_cast<std::size_t>(n), emt::kGround), Eigen::VectorXcd(n)};
      for (int k = 0; k < n; ++k) {
        // The internal node's base is the source's nominal voltage: its pu is the EMF's `pu`.
        src.pos.push_back(out_.add_node({name, k + 1, base_ln_v}));
        src.e_peak_v(k) = std::polar(kSqrt2 * e_rms_v, (s.angle_deg - 360.0 / n * k) * std::numbers::pi / 180.0);
      }
      const Eigen::MatrixXd l_h = s.z_ohm.imag() / omega_;
      if (l_h.diagonal().minCoeff() <= 0.0) fail(name, "needs a series reactance > 0 on every phase (X1, X0)");
      out_.lines.push_back({name + ".z", src.pos, nodes(name, s.terminal), s.z_ohm.real(), l_h,
                            Eigen::MatrixXd::Zero(n, n)});
      out_.sources.push_back(std::move(src));
    }
  }

  void add_lines() {
    for (const network::Line& l : net_.lines) {
      const std::string name = element_name("line", l.name);
      const std::vector<NodeIndex> from = nodes(name, l.from), to = nodes(name, l.to);
      if (from.size() != static_cast<std::size_t>(l.phases) || to.size() != from.size()) {
        fail(name, "terminals do not have one node per phase");
      }
      if (is_switch_line(l)) {
        const bool hold_open = held_open_.erase(network::to_lower(l.name)) > 0;
        out_.switches.push_back({name, from, to, l.closed && !hold_open, switch_closed_r_ohm(l),
                                 options_.switch_open_r_ohm});
        continue;
      }
      const Eigen::MatrixXd l_h = l.x_ohm / omega_;
      if (l_h.diagonal().minCoeff() <= 0.0) {
        fail(name, "series reactance must be > 0 on every phase (a line with C but no X is not a switch)");
      }
      // An open line that is not a switch carries nothing: left out, as the phasor solver does.
      if (!l.closed) continue;
      out_.lines.push_back({name, from, to, l.r_ohm, l_h, l.c_farad});
    }
  }

  void add_loads() {
    for (const network::Load& l : net_.loads) {
      const std::string name = element_name("load", l.name);
      ShuntBranches s{name, ShuntKind::load, {}, {}, {}};
      for (const network::LoadPhase& piece : l.pieces) {
        if (!(piece.v_rated_v > 0.0)) fail(name, "rated voltage must be > 0");
        s.from.push_back(node(name, l.bus, piece.from_node));
        s.to.push_back(node(name, l.bus, piece.to_node));
        s.branches.push_back(emt::PhaseImpedance::from_power(piece.p_w, piece.q_var, piece.v_rated_v, out_.frequency_hz));
      }
      add_shunt(std::move(s));
    }
  }

  void add_capacitors() {
    for (const network::Capacitor& c : net_.capacitors) {
      const std::string name = element_name("capacitor", c.name);
      ShuntBranches s{name, ShuntKind::capacitor, {}, {}, {}};
      for (const network::ShuntPhase& piece : c.pieces) {
        s.from.push_back(node(name, c.bus, piece.from_node));
        s.to.push_back(node(name, c.bus, piece.to_node));
        emt::PhaseImpedance z;
        if (piece.b_siemens > 0.0) z.c_f = piece.b_siemens / omega_;
        if (piece.b_siemens < 0.0) z.l_h = -1.0 / (omega_ * piece.b_siemens);
        s.branches.push_back(z);
      }
      add_shunt(std::move(s));
    }
  }

  void add_shunt(ShuntBranches s) {
    if (s.branches.empty()) fail(s.name, "has no phases");
    if (s.branches.size() > 3) fail(s.name, "more than 3 branches");
    for (std::size_t k = 0; k < s.from.size(); ++k)
      if (s.from[k] == s.to[k]) fail(s.name, "a branch connects node " + out_.node_name(s.from[k]) + " to itself");
    out_.shunts.push_back(std::move(s));
  }

  // Leg connection of a winding, with OpenDSS's ANSI rule the phasor solver also follows
  // (network::delta_legs); a single-phase delta is one leg between its two conductors.
  static emt::WindingConnection leg_connection(const network::Transformer& t, std::size_t w) {
    if (t.windings[w].connection == Connection::wye || t.phases == 1) return emt::WindingConnection::wye;
    return network::delta_legs(t, w) == network::DeltaLegs::ac_ba_cb ? emt::WindingConnection::delta_ac
                                                                     : emt::WindingConnection::delta_ab;
  }

  void add_transformers() {
    for (const network::Transformer& t : net_.transformers) {
      const std::string name = element_name("transformer", t.name);
      if (t.windings.size() != 2) fail(name, "only two-winding transformers are supported");
      if (t.phases != 1 && t.phases != 3) fail(name, "phases must be 1 or 3");
      if (t.xhl_percent <= 0.0) fail(name, "XHL must be > 0 (the leakage is the only series element)");
      for (const network::Winding& w : t.windings)
        if (!(w.kva_rated > 0.0) || !(w.kv_rated > 0.0)) fail(name, "winding kV and kVA must be > 0");
      TransformerSpec spec{name, {}};
      emt::TransformerParameters<2>& p = spec.parameters;
      p.phases = t.phases;
      p.rated_va = t.windings[0].kva_rated * 1e3;
      p.frequency_hz = out_.frequency_hz;
      p.x_pu = {network::leakage_x_pu(t)};
      std::map<NodeIndex, double> antifloat_s;
      for (std::size_t w = 0; w < 2; ++w) {
        const network::Winding& nw = t.windings[w];
        const std::vector<NodeIndex> n = nodes(name, nw.terminal);
        if (n.size() != static_cast<std::size_t>(t.phases) + 1) fail(name, "winding terminal needs phases + 1 conductors");
        emt::Winding& ew = p.windings[w];
        ew.connection = leg_connection(t, w);
        ew.rated_v = nw.kv_rated * 1e3;
        ew.tap = nw.tap;
        ew.r_pu = network::winding_r_pu(t, w);  // OpenDSS's %r is on the winding's own kVA base
        const bool single_phase_delta = t.phases == 1 && nw.connection == Connection::delta;
        ew.nodes = {n[0], t.phases == 3 ? n[1] : emt::kGround, t.phases == 3 ? n[2] : emt::kGround};
        ew.neutral = single_phase_delta ? n[1] : n[static_cast<std::size_t>(t.phases)];
        add_antifloat(t, w, ew, antifloat_s);
      }
      out_.transformers.push_back(std::move(spec));
      for (const auto& [n, g] : antifloat_s)
        out_.resistors.push_back({name + ".antifloat." + out_.node_name(n), n, emt::kGround, 1.0 / g});
    }
  }

  // OpenDSS's anti-floating device (network::antifloat_conductance_s) on every winding leg, so
  // that an ungrounded winding (XFM1's delta 480 V side) keeps a reference.
  void add_antifloat(const network::Transformer& t, std::size_t w, const emt::Winding& ew,
                     std::map<NodeIndex, double>& g_per_node) const {
    if (t.ppm_antifloat <= 0.0) return;
    const network::Winding& nw = t.windings[w];
    const double s_phase_va = nw.kva_rated * 1e3 / t.phases;
    const double g_s = network::antifloat_conductance_s(t, network::winding_leg_voltage_v(t, w), s_phase_va);
    for (int leg = 0; leg < t.phases; ++leg) {
      const auto [a, b] = leg_terminals(ew, t.phases, leg);
      for (NodeIndex end : {a, b})
        if (end != emt::kGround) g_per_node[end] += g_s;
    }
  }

  const network::Network& net_;
  const AssemblyOptions& options_;
  double omega_ = 0.0;
  std::set<std::string> held_open_;
  CircuitDescription out_;
};

}  // namespace

bool is_switch_line(const network::Line& line) {
  return line.is_switch || (line.x_ohm.isZero(0.0) && line.c_farad.isZero(0.0));
}

double switch_closed_r_ohm(const network::Line& line) {
  const double r = line.r_ohm.diagonal().mean();
  if (!(r > 0.0)) throw std::invalid_argument(element_name("line", line.name) + ": a switch needs a resistance > 0");
  return r;
}

std::string element_name(const std::string& opendss_class, const std::string& name) {
  return opendss_class + "." + network::to_lower(name);
}

CircuitDescription describe_network(const network::Network& network, const AssemblyOptions& options) {
  return Describer(network, options).run();
}

network::Network phasor_equivalent_network(network::Network network, const AssemblyOptions& options) {
  std::set<std::string> held_open;
  for (const std::string& s : options.open_switches) held_open.insert(network::to_lower(s));
  for (network::Line& l : network.lines) {
    if (!is_switch_line(l)) continue;
    l.r_ohm = switch_closed_r_ohm(l) * Eigen::MatrixXd::Identity(l.phases, l.phases);
    l.x_ohm.setZero(l.phases, l.phases);
    l.c_farad.setZero(l.phases, l.phases);
    if (held_open.count(network::to_lower(l.name)) > 0) l.closed = false;
  }
  return network;
}

}  // namespace nmg::feeder
