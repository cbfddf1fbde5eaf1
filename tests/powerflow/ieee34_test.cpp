// IEEE 34 (ieee34Mod1.dss, read unchanged) at the published taps of Run_IEEE34Mod1.dss's second
// script. Its published profile is not in this repository, so the check is conservation: the
// sources' power equals what every element absorbs, each computed from its own data and the
// solved voltages (not from the nodal matrix), in P and in Q.
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/network/transformer_conventions.hpp"
#include "nmg/powerflow/load_models.hpp"
#include "nmg/powerflow/powerflow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <numbers>

namespace nmg::powerflow {
namespace {

using C = std::complex<double>;

// Run_IEEE34Mod1.dss: "Force Regulator Transformer taps ... to the same values reported in the
// published results": 12/5/5 and 13/11/12.
const network::TapSteps kPublishedTaps{{"creg1a", 12}, {"creg1b", 5}, {"creg1c", 5},
                                       {"creg2a", 13}, {"creg2b", 11}, {"creg2c", 12}};

struct Solved {
  network::Network net;
  PowerFlowResult r;
};

Solved solve_ieee34() {
  Solved s{network::read_opendss(std::filesystem::path(NMG_SOURCE_DIR) / "configs" / "ieee34" / "ieee34Mod1.dss"), {}};
  network::set_regulator_taps(s.net, kPublishedTaps);
  s.r = solve(s.net);
  return s;
}

struct Balance {
  C loads, lines, capacitors, transformers;
  C absorbed() const { return loads + lines + capacitors + transformers; }
};

class Accounting {
 public:
  explicit Accounting(const Solved& s) : s_(s) {}

  Balance run() {
    Balance b;
    for (const network::Load& l : s_.net.loads)
      for (const network::LoadPhase& p : l.pieces)
        b.loads += two_terminal(l.bus, p.from_node, p.to_node, [&](C v) {
          return load_piece_current(l, C(p.p_w, p.q_var), p.v_rated_v, v);
        });
    for (const network::Capacitor& c : s_.net.capacitors)
      for (const network::ShuntPhase& p : c.pieces)
        b.capacitors += two_terminal(c.bus, p.from_node, p.to_node, [&](C v) { return C(0.0, p.b_siemens) * v; });
    for (const network::Line& l : s_.net.lines)
      if (l.closed) b.lines += line(l);
    // Last: a transformer's winding-2 current is what the other elements draw from its nodes.
    for (const network::Transformer& t : s_.net.transformers) b.transformers += transformer(t);
    return b;
  }

 private:
  C v(const std::string& bus, int node) const { return node == 0 ? C{} : s_.r.at(bus, node).v_volt; }

  template <class Current>
  C two_terminal(const std::string& bus, int from, int to, Current current) {
    const C i = current(v(bus, from) - v(bus, to));
    drawn_[{bus, from}] += i;
    drawn_[{bus, to}] -= i;
    return (v(bus, from) - v(bus, to)) * std::conj(i);
  }

  C line(const network::Line& l) {
    const int n = l.phases;
    Eigen::VectorXcd v1(n), v2(n);
    for (int k = 0; k < n; ++k) {
      v1(k) = v(l.from.bus, l.from.nodes[static_cast<std::size_t>(k)]);
      v2(k) = v(l.to.bus, l.to.nodes[static_cast<std::size_t>(k)]);
    }
    const double omega = 2.0 * std::numbers::pi * s_.net.base_frequency_hz;
    const Eigen::MatrixXcd y_half = C(0.0, omega / 2.0) * l.c_farad.cast<C>();
    const Eigen::VectorXcd series = network::series_impedance_ohm(l).lu().solve(v1 - v2);
    const Eigen::VectorXcd i1 = series + y_half * v1, i2 = -series + y_half * v2;
    for (int k = 0; k < n; ++k) {
      drawn_[{l.from.bus, l.from.nodes[static_cast<std::size_t>(k)]}] += i1(k);
      drawn_[{l.to.bus, l.to.nodes[static_cast<std::size_t>(k)]}] += i2(k);
    }
    return (v1.array() * i1.conjugate().array()).sum() + (v2.array() * i2.conjugate().array()).sum();
  }

  // IEEE 34's transformers all have a wye winding 2: leg k carries the current its node k
  // delivers. Copper: |I|^2 times the leakage referred to winding 2 at its tap; plus the
  // anti-floating conductances at both ends of every leg.
  C transformer(const network::Transformer& t) const {
    const network::Winding& w2 = t.windings[1];
    EXPECT_EQ(w2.connection, network::Connection::wye) << t.name;
    const double s_phase = t.windings[0].kva_rated * 1e3 / t.phases;
    const double v2 = network::winding_leg_voltage_v(t, 1) * w2.tap;
    const C z2 = C(network::leakage_r_pu(t), network::leakage_x_pu(t)) * (v2 * v2 / s_phase);
    C s;
    for (int k = 0; k < t.phases; ++k) {
      const auto it = drawn_.find({w2.terminal.bus, w2.terminal.nodes[static_cast<std::size_t>(k)]});
      const C i = it == drawn_.end() ? C{} : it->second;
      s += std::norm(i) * z2;
    }
    for (std::size_t w = 0; w < 2; ++w) {
      const network::Winding& wd = t.windings[w];
      const double g = network::antifloat_conductance_s(t, network::winding_leg_voltage_v(t, w), s_phase);
      for (int k = 0; k < t.phases; ++k) {  // every leg touches its phase node and, on a wye, the neutral
        const int a = wd.terminal.nodes[static_cast<std::size_t>(k)];
        const int b = wd.connection == network::Connection::wye ? wd.terminal.nodes.back()
                                                                 : wd.terminal.nodes[static_cast<std::size_t>((k + 1) % t.phases)];
        s += g * (std::norm(v(wd.terminal.bus, a)) + std::norm(v(wd.terminal.bus, b)));
      }
    }
    return s;
  }

  const Solved& s_;
  std::map<std::pair<std::string, int>, C> drawn_;  // current from each node into the elements
};

TEST(Ieee34, SourcePowerEqualsLoadsPlusLossesInPAndQ) {
  const Solved s = solve_ieee34();
  const Balance b = Accounting(s).run();
  const C source = s.r.source_power_va;
  std::cout << "IEEE 34: source " << source / 1e3 << " kVA; loads " << b.loads / 1e3 << ", lines " << b.lines / 1e3
            << ", capacitors " << b.capacitors / 1e3 << ", transformers " << b.transformers / 1e3
            << "; mismatch " << std::abs(source - b.absorbed()) << " VA, " << s.r.iterations << " iterations\n";
  EXPECT_LT(std::abs(source.real() - b.absorbed().real()), 1e-6 * std::abs(source));
  EXPECT_LT(std::abs(source.imag() - b.absorbed().imag()), 1e-6 * std::abs(source));
  // Plausible: the lines lose power and the capacitors deliver vars.
  EXPECT_GT(b.lines.real(), 0.0);
  EXPECT_LT(b.capacitors.imag(), 0.0);
  EXPECT_GT(b.transformers.real(), 0.0);
}

// Every node-phase of the 24.9 kV and 4.16 kV parts inside 0.9-1.1 pu; the far end (890, behind
// the 4.16 kV transformer) is the lowest, as in the IEEE document.
TEST(Ieee34, SolvesWithEveryNodeInsideTheServiceBand) {
  const Solved s = solve_ieee34();
  double lowest = 2.0;
  std::string lowest_at;
  for (const NodeVoltage& v : s.r.voltages) {
    EXPECT_TRUE(v.energized) << v.bus;
    EXPECT_GT(v.magnitude_pu(), 0.9) << v.bus << "." << v.node;
    EXPECT_LT(v.magnitude_pu(), 1.1) << v.bus << "." << v.node;
    if (v.bus != "sourcebus" && v.magnitude_pu() < lowest) lowest = v.magnitude_pu(), lowest_at = v.bus;
  }
  std::cout << "IEEE 34: lowest " << lowest << " pu at " << lowest_at << ", " << s.r.iterations << " iterations\n";
  EXPECT_EQ(lowest_at, "890");
}

}  // namespace
}  // namespace nmg::powerflow
