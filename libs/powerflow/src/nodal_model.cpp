#include "nodal_model.hpp"

#include <cmath>
#include <deque>
#include <numbers>
#include <stdexcept>

#include "nmg/network/transformer_conventions.hpp"

namespace nmg::powerflow::detail {
namespace {

using network::Connection;
using network::Network;

const double kSqrt3 = std::sqrt(3.0);

// Buses a source reaches through closed lines and transformers.
std::vector<bool> energized_buses(const Network& net, const std::map<std::string, std::size_t>& bus_index) {
  std::vector<std::vector<std::size_t>> adjacent(net.buses.size());
  auto link = [&](const std::string& a, const std::string& b) {
    adjacent[bus_index.at(a)].push_back(bus_index.at(b));
    adjacent[bus_index.at(b)].push_back(bus_index.at(a));
  };
  for (const network::Line& l : net.lines)
    if (l.closed) link(l.from.bus, l.to.bus);
  for (const network::Transformer& t : net.transformers) link(t.windings[0].terminal.bus, t.windings[1].terminal.bus);
  std::vector<bool> reached(net.buses.size(), false);
  std::deque<std::size_t> queue;
  for (const network::VoltageSource& s : net.sources) {
    reached[bus_index.at(s.terminal.bus)] = true;
    queue.push_back(bus_index.at(s.terminal.bus));
  }
  while (!queue.empty()) {
    const std::size_t b = queue.front();
    queue.pop_front();
    for (std::size_t next : adjacent[b])
      if (!reached[next]) {
        reached[next] = true;
        queue.push_back(next);
      }
  }
  return reached;
}

class Assembler {
 public:
  Assembler(const Network& net, NodalModel& model) : net_(net), model_(model) {
    for (std::size_t b = 0; b < net.buses.size(); ++b) bus_index_[net.buses[b].name] = b;
  }

  void number_nodes() {
    model_.bus_energized = energized_buses(net_, bus_index_);
    for (std::size_t b = 0; b < net_.buses.size(); ++b) {
      if (!model_.bus_energized[b]) continue;
      const network::Bus& bus = net_.buses[b];
      if (bus.base_kv_ll <= 0.0) throw std::runtime_error("bus " + bus.name + " has no voltage base");
      for (int node : bus.nodes) {
        model_.index[{b, node}] = static_cast<int>(model_.nodes.size());
        model_.nodes.push_back({b, node, bus.base_kv_ll * 1e3 / kSqrt3});
      }
    }
    model_.source_current.assign(model_.nodes.size(), Complex{});
  }

  // Unknown of a node of a bus, -1 for ground.
  int unknown(const std::string& bus, int node) const {
    if (node == 0) return -1;
    const auto it = model_.index.find({bus_index_.at(bus), node});
    if (it == model_.index.end()) throw std::logic_error("node " + bus + "." + std::to_string(node) + " not numbered");
    return it->second;
  }
  std::vector<int> unknowns(const network::Terminal& t) const {
    std::vector<int> out;
    for (int node : t.nodes) out.push_back(unknown(t.bus, node));
    return out;
  }
  bool energized(const std::string& bus) const { return model_.bus_energized[bus_index_.at(bus)]; }

  void stamp(const std::vector<int>& idx, const Eigen::MatrixXcd& y) {
    for (std::size_t i = 0; i < idx.size(); ++i)
      for (std::size_t j = 0; j < idx.size(); ++j)
        if (idx[i] >= 0 && idx[j] >= 0 && y(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) != Complex{})
          triplets_.emplace_back(idx[i], idx[j], y(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  }
  void stamp_two_terminal(int a, int b, Complex y) {
    Eigen::MatrixXcd m(2, 2);
    m << y, -y, -y, y;
    stamp({a, b}, m);
  }

  void add_sources() {
    for (const network::VoltageSource& s : net_.sources) {
      const int n = static_cast<int>(s.terminal.nodes.size());
      const Eigen::MatrixXcd y = s.z_ohm.inverse();
      if (!y.allFinite()) throw std::runtime_error("source " + s.name + " has a singular impedance matrix");
      // Base kV is line-to-line except for a 1-phase source, where OpenDSS takes it line-to-neutral.
      const double e_volt = s.pu * s.base_kv_ll * 1e3 / (n == 1 ? 1.0 : kSqrt3);
      Eigen::VectorXcd e(n);
      for (int k = 0; k < n; ++k)
        e(k) = std::polar(e_volt, (s.angle_deg - 360.0 / n * k) * std::numbers::pi / 180.0);
      const std::vector<int> idx = unknowns(s.terminal);
      stamp(idx, y);
      const Eigen::VectorXcd norton = y * e;
      for (int k = 0; k < n; ++k)
        if (idx[static_cast<std::size_t>(k)] >= 0) model_.source_current[static_cast<std::size_t>(idx[static_cast<std::size_t>(k)])] += norton(k);
    }
  }

  void add_lines() {
    const double omega = 2.0 * std::numbers::pi * net_.base_frequency_hz;
    for (const network::Line& l : net_.lines) {
      if (!l.closed || !energized(l.from.bus)) continue;  // an open section carries nothing
      const Eigen::MatrixXcd z = network::series_impedance_ohm(l);
      const Eigen::MatrixXcd ys = z.inverse();
      if (!ys.allFinite() || z.isZero(0.0)) throw std::runtime_error("line " + l.name + " has a singular impedance matrix");
      const Eigen::MatrixXcd yc_half = Complex(0.0, omega / 2.0) * l.c_farad.cast<Complex>();
      const int n = l.phases;
      Eigen::MatrixXcd prim(2 * n, 2 * n);
      prim << ys + yc_half, -ys, -ys, ys + yc_half;
      std::vector<int> idx = unknowns(l.from);
      const std::vector<int> to = unknowns(l.to);
      idx.insert(idx.end(), to.begin(), to.end());
      stamp(idx, prim);
    }
  }

  // Per phase: ideal ratio 1:t and the leakage impedance on winding 2's side, in winding
  // voltages, in ohms of winding 2's tapped voltage: OpenDSS's Y_term = A Y_1Volt A^T with
  // A_k = 1 / (VBase_k tap_k) refers the per-unit leakage to every winding at its tap
  // (Transformer.pas, CalcY_Terminal; docs/network.md); then mapped onto the conductors (wye: phase to neutral; delta: the legs OpenDSS's
  // ANSI connection gives, network::delta_legs). Conventions: transformer_conventions.hpp.
  void add_transformers() {
    for (const network::Transformer& t : net_.transformers) {
      if (!energized(t.windings[0].terminal.bus)) continue;
      const int p = t.phases;
      const network::Winding& w1 = t.windings[0];
      const network::Winding& w2 = t.windings[1];
      const double s_phase = w1.kva_rated * 1e3 / p;
      const Complex z_pu(network::leakage_r_pu(t), network::leakage_x_pu(t));
      if (z_pu == Complex{}) throw std::runtime_error("transformer " + t.name + " has zero leakage impedance");
      const double v1 = network::winding_leg_voltage_v(t, 0), v2 = network::winding_leg_voltage_v(t, 1);
      const double v2_tapped = v2 * w2.tap;
      const Complex y = 1.0 / (z_pu * (v2_tapped * v2_tapped / s_phase));
      const double ratio = (v2 * w2.tap) / (v1 * w1.tap);
      Eigen::Matrix2cd yw;
      yw << y * ratio * ratio, -y * ratio, -y * ratio, y;
      int delta_step[2];  // leg k of a delta joins phases k and (k + step) mod p
      for (std::size_t w = 0; w < 2; ++w)
        delta_step[w] = network::delta_legs(t, w) == network::DeltaLegs::ac_ba_cb ? p - 1 : 1;
      const double g_ppm[2] = {network::antifloat_conductance_s(t, v1, s_phase),
                               network::antifloat_conductance_s(t, v2, s_phase)};

      const int conductors = p + 1;
      Eigen::MatrixXcd prim = Eigen::MatrixXcd::Zero(2 * conductors, 2 * conductors);
      for (int k = 0; k < p; ++k) {
        int ends[2][2];
        for (int w = 0; w < 2; ++w) {
          const bool delta = t.windings[static_cast<std::size_t>(w)].connection == Connection::delta;
          const int a = delta && p == 1 ? 0 : k;
          const int b = delta ? (p == 1 ? 1 : (k + delta_step[w]) % p) : p;
          ends[w][0] = w * conductors + a;
          ends[w][1] = w * conductors + b;
          prim(ends[w][0], ends[w][0]) += g_ppm[w];
          prim(ends[w][1], ends[w][1]) += g_ppm[w];
        }
        for (int wi = 0; wi < 2; ++wi)
          for (int wj = 0; wj < 2; ++wj)
            for (int si = 0; si < 2; ++si)
              for (int sj = 0; sj < 2; ++sj)
                prim(ends[wi][si], ends[wj][sj]) += (si == sj ? 1.0 : -1.0) * yw(wi, wj);
      }
      std::vector<int> idx = unknowns(w1.terminal);
      const std::vector<int> second = unknowns(w2.terminal);
      idx.insert(idx.end(), second.begin(), second.end());
      stamp(idx, prim);
    }
  }

  void add_capacitors() {
    for (const network::Capacitor& c : net_.capacitors) {
      if (!energized(c.bus)) continue;
      for (const network::ShuntPhase& piece : c.pieces)
        stamp_two_terminal(unknown(c.bus, piece.from_node), unknown(c.bus, piece.to_node), Complex(0.0, piece.b_siemens));
    }
  }

  void add_loads(bool constant_impedance) {
    for (const network::Load& l : net_.loads) {
      if (!energized(l.bus)) continue;
      for (const network::LoadPhase& piece : l.pieces) {
        LoadTerm term;
        term.from = unknown(l.bus, piece.from_node);
        term.to = unknown(l.bus, piece.to_node);
        term.s_va = Complex(piece.p_w, piece.q_var);
        term.v_rated_v = piece.v_rated_v;
        term.load = &l;
        term.y_nominal = std::conj(term.s_va) / (piece.v_rated_v * piece.v_rated_v);
        stamp_two_terminal(term.from, term.to, term.y_nominal);
        if (!constant_impedance && l.model != network::LoadModel::constant_impedance) model_.loads.push_back(term);
      }
    }
  }

  void finish() {
    const auto n = static_cast<Eigen::Index>(model_.nodes.size());
    model_.y.resize(n, n);
    model_.y.setFromTriplets(triplets_.begin(), triplets_.end());
    model_.y.makeCompressed();
    for (Eigen::Index i = 0; i < n; ++i)
      if (model_.y.coeff(i, i) == Complex{}) {
        const NodeInfo& info = model_.nodes[static_cast<std::size_t>(i)];
        throw std::runtime_error("node " + net_.buses[info.bus].name + "." + std::to_string(info.node) +
                                 " is connected to nothing");
      }
  }

 private:
  const Network& net_;
  NodalModel& model_;
  std::map<std::string, std::size_t> bus_index_;
  std::vector<Eigen::Triplet<Complex>> triplets_;
};

}  // namespace

NodalModel build_nodal_model(const Network& network, bool constant_impedance_loads) {
  if (network.sources.empty()) throw std::runtime_error("the network has no voltage source");
  NodalModel model;
  Assembler a(network, model);
  a.number_nodes();
  a.add_sources();
  a.add_lines();
  a.add_transformers();
  a.add_capacitors();
  a.add_loads(constant_impedance_loads);
  a.finish();
  return model;
}

}  // namespace nmg::powerflow::detail
