#include "network_builder.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>

namespace nmg::network::detail {
namespace {

const double kSqrt3 = std::sqrt(3.0);

// Node of each conductor: as written, then OpenDSS defaults (1..phases when no node is
// written, ground for every conductor not written).
std::vector<int> conductor_nodes(const BusSpec& bus, int conductors, int phases, const ValueContext& ctx) {
  if (static_cast<int>(bus.nodes.size()) > conductors)
    ctx.fail("bus '" + bus.name + "' lists " + std::to_string(bus.nodes.size()) + " nodes but the element has " +
             std::to_string(conductors) + " conductors");
  std::vector<int> nodes(static_cast<std::size_t>(conductors), 0);
  if (bus.nodes.empty()) {
    for (int k = 0; k < phases && k < conductors; ++k) nodes[static_cast<std::size_t>(k)] = k + 1;
  } else {
    std::copy(bus.nodes.begin(), bus.nodes.end(), nodes.begin());
  }
  return nodes;
}

ValueContext context(const ElementSpec& e, const std::string& cls, const std::string& property) {
  return {e.where, cls + "." + e.name, property};
}

class Builder {
 public:
  explicit Builder(const FeederSpec& f) : f_(f) {}

  Network build() {
    net_.name = f_.circuit_name;
    net_.base_frequency_hz = f_.base_frequency_hz;
    net_.voltage_bases_kv = f_.voltage_bases_kv;
    for (const VsourceSpec& s : f_.vsources) add_source(s);
    for (const TransformerSpec& s : f_.transformers) add_transformer(s);
    for (const RegControlSpec& s : f_.regcontrols) add_regcontrol(s);
    for (const LineSpec& s : f_.lines) add_line(s);
    for (const LoadSpec& s : f_.loads) add_load(s);
    for (const CapacitorSpec& s : f_.capacitors) add_capacitor(s);
    finish_buses();
    assign_voltage_bases();
    return std::move(net_);
  }

 private:
  Terminal terminal(const BusSpec& bus, int conductors, int phases, const ValueContext& ctx) {
    Terminal t{bus.name, conductor_nodes(bus, conductors, phases, ctx)};
    std::vector<int>& known = bus_nodes_[bus.name];
    if (known.empty() && std::find(bus_order_.begin(), bus_order_.end(), bus.name) == bus_order_.end())
      bus_order_.push_back(bus.name);
    for (int n : t.nodes)
      if (n != 0) known.push_back(n);
    return t;
  }

  void add_source(const VsourceSpec& s) {
    const ValueContext ctx = context(s, "vsource", "bus1");
    VoltageSource v;
    v.name = s.name;
    v.terminal = terminal(s.bus, s.phases, s.phases, ctx);
    v.base_kv_ll = s.base_kv;
    v.pu = s.pu;
    v.angle_deg = s.angle_deg;
    double r1 = s.r1, x1 = s.x1, r0 = s.r0, x0 = s.x0;
    if (!s.z_given) {  // from the short-circuit levels, as OpenDSS's Vsource does
      const double z1 = s.base_kv * s.base_kv / s.mva_sc3;
      x1 = z1 / std::sqrt(1.0 + 1.0 / (s.x1r1 * s.x1r1));
      r1 = x1 / s.x1r1;
      const double isc1_a = s.mva_sc1 * 1e3 / (kSqrt3 * s.base_kv);
      const double a = 1.0 + s.x0r0 * s.x0r0;
      const double b = 4.0 * (r1 + x1 * s.x0r0);
      const double vth = 3.0 * s.base_kv * 1e3 / kSqrt3 / isc1_a;
      const double c = 4.0 * (r1 * r1 + x1 * x1) - vth * vth;
      const double disc = b * b - 4.0 * a * c;
      if (disc < 0.0) context(s, "vsource", "mvasc1").fail("MVAsc1 and MVAsc3 give no real zero-sequence impedance");
      r0 = std::max((-b + std::sqrt(disc)) / (2.0 * a), (-b - std::sqrt(disc)) / (2.0 * a));
      x0 = r0 * s.x0r0;
    }
    const std::complex<double> z1(r1, x1), z0(r0, x0);
    const int n = s.phases;
    v.z_ohm = Eigen::MatrixXcd::Constant(n, n, (z0 - z1) / 3.0);
    v.z_ohm.diagonal().setConstant((2.0 * z1 + z0) / 3.0);
    if (n == 1) v.z_ohm(0, 0) = (2.0 * z1 + z0) / 3.0;
    net_.sources.push_back(std::move(v));
  }

  void add_transformer(const TransformerSpec& s) {
    Transformer t;
    t.name = s.name;
    t.phases = s.phases;
    t.xhl_percent = s.xhl_percent;
    t.ppm_antifloat = s.ppm;
    t.min_tap = s.min_tap;
    t.max_tap = s.max_tap;
    t.num_taps = s.num_taps;
    t.bank = s.bank;
    for (std::size_t w = 0; w < s.windings.size(); ++w) {
      const WindingSpec& ws = s.windings[w];
      const ValueContext ctx = context(s, "transformer", "bus (winding " + std::to_string(w + 1) + ")");
      if (!ws.has_bus) ctx.fail("bus not given");
      if (ws.kv <= 0.0 || ws.kva <= 0.0) ctx.fail("kV and kVA must be positive");
      Winding win;
      win.terminal = terminal(ws.bus, s.phases + 1, s.phases, ctx);
      win.connection = ws.delta ? Connection::delta : Connection::wye;
      win.kv_rated = ws.kv;
      win.kva_rated = ws.kva;
      win.r_percent = ws.r_percent;
      win.tap = ws.tap;
      t.windings.push_back(std::move(win));
    }
    net_.transformers.push_back(std::move(t));
  }

  void add_regcontrol(const RegControlSpec& s) {
    const ValueContext ctx = context(s, "regcontrol", "transformer");
    const auto it = std::find_if(net_.transformers.begin(), net_.transformers.end(),
                                 [&](const Transformer& t) { return t.name == s.transformer; });
    if (s.transformer.empty()) ctx.fail("transformer not given");
    if (it == net_.transformers.end()) ctx.fail("transformer '" + s.transformer + "' is not defined");
    if (s.winding < 1 || s.winding > static_cast<int>(it->windings.size()))
      context(s, "regcontrol", "winding").fail("winding " + std::to_string(s.winding) + " does not exist");
    net_.regulators.push_back({s.name, s.transformer, s.winding, s.vreg, s.band, s.ptratio, s.ctprim, s.r, s.x});
  }

  void add_line(const LineSpec& s) {
    const ValueContext ctx = context(s, "line", "bus1");
    if (!s.has_bus1) ctx.fail("bus1 not given");
    if (!s.has_bus2) context(s, "line", "bus2").fail("bus2 not given");
    const int n = s.z.nphases;
    if (s.phases_given && s.phases != n)
      context(s, "line", "phases").fail("phases=" + std::to_string(s.phases) + " but linecode '" + s.linecode +
                                        "' has nphases=" + std::to_string(n));
    Line l;
    l.name = s.name;
    l.phases = n;
    l.from = terminal(s.bus1, n, n, ctx);
    l.to = terminal(s.bus2, n, n, context(s, "line", "bus2"));
    // A linecode's unit converts the line length; impedances given on the line are per its own unit.
    const bool code_unit = s.impedance_from_code && s.z.unit != LengthUnit::none;
    double scale = s.length;
    if (code_unit && s.length_unit != LengthUnit::none) scale *= meters_per(s.length_unit) / meters_per(s.z.unit);
    if (s.length_unit != LengthUnit::none) l.length_m = s.length * meters_per(s.length_unit);
    else if (code_unit) l.length_m = s.length * meters_per(s.z.unit);
    l.r_ohm = s.z.r_matrix() * scale;
    l.x_ohm = s.z.x_matrix() * scale;
    l.c_farad = s.z.c_matrix_nf() * (1e-9 * scale);
    l.is_switch = s.is_switch;
    l.closed = s.closed;
    l.linecode = s.linecode;
    net_.lines.push_back(std::move(l));
  }

  // The conductors a load or capacitor spans, phase by phase: line to neutral (wye, or
  // any single-phase element: its second node), or line to line (three-phase delta).
  struct ShuntLayout {
    std::string bus;
    std::vector<std::pair<int, int>> pieces;  // from node, to node
    double piece_v_rated_v = 0.0;             // voltage across one piece at the rated kV
  };

  ShuntLayout shunt_layout(const ShuntElementSpec& s, const ValueContext& ctx) {
    if (!s.has_bus) ctx.fail("bus1 not given");
    const int n = s.phases;
    const bool line_to_line = s.delta && n == 3;
    const Terminal t = terminal(s.bus, line_to_line ? 3 : n + 1, n, ctx);
    ShuntLayout layout{t.bus, {}, (s.delta || n == 1) ? s.kv * 1e3 : s.kv * 1e3 / kSqrt3};
    for (int k = 0; k < n; ++k) {
      const int from = t.nodes[static_cast<std::size_t>(k)];
      const int to = line_to_line ? t.nodes[static_cast<std::size_t>((k + 1) % 3)]
                                  : t.nodes[static_cast<std::size_t>(n == 1 ? 1 : n)];
      if (from == to) ctx.fail("phase " + std::to_string(k + 1) + " connects a node to itself");
      layout.pieces.emplace_back(from, to);
    }
    return layout;
  }

  void add_load(const LoadSpec& s) {
    const ShuntLayout layout = shunt_layout(s, context(s, "load", "bus1"));
    Load l;
    l.name = s.name;
    l.bus = layout.bus;
    l.phases = s.phases;
    l.connection = s.delta ? Connection::delta : Connection::wye;
    l.model = static_cast<LoadModel>(s.model);
    l.vmin_pu = s.vminpu;
    l.vmax_pu = s.vmaxpu;
    l.vlow_pu = s.vlowpu;
    l.cvr_watts = s.cvrwatts;
    l.cvr_vars = s.cvrvars;
    if (l.model == LoadModel::zipv) {
      if (s.zipv.empty()) context(s, "load", "zipv").fail("model=8 needs ZIPV (7 values)");
      std::copy(s.zipv.begin(), s.zipv.end(), l.zipv.begin());
    }
    l.kv_rated = s.kv;
    l.p_w = s.kw * 1e3;
    const double kvar = s.kvar_from_pf ? s.kw * std::sqrt(1.0 / (s.pf * s.pf) - 1.0) * (s.pf < 0.0 ? -1.0 : 1.0) : s.kvar;
    l.q_var = kvar * 1e3;
    for (const auto& [from, to] : layout.pieces) {
      l.pieces.push_back({from, to, l.p_w / s.phases, l.q_var / s.phases, layout.piece_v_rated_v});
    }
    net_.loads.push_back(std::move(l));
  }

  void add_capacitor(const CapacitorSpec& s) {
    const ShuntLayout layout = shunt_layout(s, context(s, "capacitor", "bus1"));
    Capacitor c;
    c.name = s.name;
    c.bus = layout.bus;
    c.phases = s.phases;
    c.connection = s.delta ? Connection::delta : Connection::wye;
    c.kvar_rated = s.kvar;
    c.kv_rated = s.kv;
    const double v = layout.piece_v_rated_v;
    for (const auto& [from, to] : layout.pieces) c.pieces.push_back({from, to, s.kvar * 1e3 / s.phases / (v * v)});
    net_.capacitors.push_back(std::move(c));
  }

  void finish_buses() {
    for (const std::string& name : bus_order_) {
      std::vector<int> nodes = bus_nodes_[name];
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      net_.buses.push_back({name, std::move(nodes), 0.0});
    }
  }

  // Nominal voltage of every bus: from the sources through lines (same voltage) and
  // transformers (rated ratio), then snapped to the nearest of `Set VoltageBases`, as OpenDSS's
  // CalcVoltageBases does. A bus no source reaches keeps 0.
  void assign_voltage_bases() {
    std::map<std::string, std::vector<std::pair<std::string, double>>> edges;
    for (const Line& l : net_.lines) {
      edges[l.from.bus].push_back({l.to.bus, 1.0});
      edges[l.to.bus].push_back({l.from.bus, 1.0});
    }
    for (const Transformer& t : net_.transformers) {
      const Winding& a = t.windings[0];
      const Winding& b = t.windings[1];
      edges[a.terminal.bus].push_back({b.terminal.bus, b.kv_rated / a.kv_rated});
      edges[b.terminal.bus].push_back({a.terminal.bus, a.kv_rated / b.kv_rated});
    }
    std::map<std::string, double> base;
    std::deque<std::string> queue;
    for (const VoltageSource& v : net_.sources) {
      base[v.terminal.bus] = v.base_kv_ll;
      queue.push_back(v.terminal.bus);
    }
    while (!queue.empty()) {
      const std::string bus = queue.front();
      queue.pop_front();
      for (const auto& [next, ratio] : edges[bus]) {
        if (base.count(next) != 0) continue;
        base[next] = base[bus] * ratio;
        queue.push_back(next);
      }
    }
    for (Bus& b : net_.buses) {
      const auto it = base.find(b.name);
      if (it == base.end()) continue;
      b.base_kv_ll = it->second;
      double best = 0.0;
      for (double candidate : net_.voltage_bases_kv)
        if (best == 0.0 || std::abs(std::log(candidate / it->second)) < std::abs(std::log(best / it->second)))
          best = candidate;
      if (best > 0.0) b.base_kv_ll = best;
    }
  }

  const FeederSpec& f_;
  Network net_;
  std::vector<std::string> bus_order_;
  std::map<std::string, std::vector<int>> bus_nodes_;
};

}  // namespace

Network build_network(const FeederSpec& feeder) { return Builder(feeder).build(); }

}  // namespace nmg::network::detail
