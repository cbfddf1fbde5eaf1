// The exported circuit rebuilt elsewhere (issue 15): a phasor solution assembled from the JSON
// document alone, by the recipe docs/network_json.md gives to other solvers, against
// `nmg powerflow --constant-impedance` (powerflow::solve of the feeder file). They agree only if
// the export carries the feeder's own switch resistance and OpenDSS's tapped leakage, as the
// power flow does.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "feeder_test_support.hpp"
#include "nmg/feeder/describe_network.hpp"
#include "nmg/feeder/network_json.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::feeder::test {
namespace {

using C = std::complex<double>;
using nlohmann::json;

Eigen::MatrixXd matrix(const json& rows) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(rows.size()));
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t j = 0; j < rows[i].size(); ++j)
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = rows[i][j].get<double>();
  return m;
}

// Node voltages (rms) of the document's circuit, sources ideal, by nodal analysis.
class JsonPhasorSolver {
 public:
  explicit JsonPhasorSolver(const json& doc) : omega_(2.0 * std::numbers::pi * doc["frequency_hz"].get<double>()) {
    for (const json& n : doc["nodes"]) index_[n["name"].get<std::string>()] = static_cast<int>(index_.size());
    const auto n = static_cast<Eigen::Index>(index_.size());
    y_ = Eigen::MatrixXcd::Zero(n, n);
    for (const json& l : doc["lines"]) {
      const Eigen::MatrixXcd z = matrix(l["r_ohm"]).cast<C>() + C(0.0, omega_) * matrix(l["l_h"]).cast<C>();
      const Eigen::MatrixXcd ys = z.inverse(), yc = C(0.0, omega_ / 2.0) * matrix(l["c_f"]).cast<C>();
      const std::vector<int> a = nodes(l["from"]), b = nodes(l["to"]);
      stamp(a, a, ys + yc);
      stamp(b, b, ys + yc);
      stamp(a, b, -ys);
      stamp(b, a, -ys);
    }
    for (const json& s : doc["switches"]) {
      const double r = s["closed"].get<bool>() ? s["closed_r_ohm"].get<double>() : s["open_r_ohm"].get<double>();
      const std::vector<int> a = nodes(s["a"]), b = nodes(s["b"]);
      for (std::size_t k = 0; k < a.size(); ++k) branch(a[k], b[k], 1.0 / r);
    }
    for (const json& s : doc["shunts"])
      for (std::size_t k = 0; k < s["from"].size(); ++k) {
        C y(0.0, omega_ * s["c_f"][k].get<double>());
        if (!s["r_ohm"][k].is_null()) y += 1.0 / s["r_ohm"][k].get<double>();
        if (!s["l_h"][k].is_null()) y += 1.0 / C(0.0, omega_ * s["l_h"][k].get<double>());
        branch(node(s["from"][k]), node(s["to"][k]), y);
      }
    for (const json& r : doc["resistors"]) branch(node(r["a"]), node(r["b"]), 1.0 / r["r_ohm"].get<double>());
    for (const json& t : doc["transformers"])
      for (const json& leg : t["legs"]) {
        // di/dt = Gamma (v - R i): in phasors i = (Gamma R + j w)^-1 Gamma v, winding by winding.
        const Eigen::MatrixXd gamma = matrix(leg["gamma_per_h"]);
        const Eigen::Vector2d r(leg["r_ohm"][0].get<double>(), leg["r_ohm"][1].get<double>());
        const Eigen::Matrix2cd yw =
            ((gamma * r.asDiagonal()).cast<C>() + C(0.0, omega_) * Eigen::Matrix2cd::Identity()).inverse() * gamma.cast<C>();
        for (int i = 0; i < 2; ++i)
          for (int j = 0; j < 2; ++j) {
            const int ai = node(leg["windings"][i][0]), bi = node(leg["windings"][i][1]);
            const int aj = node(leg["windings"][j][0]), bj = node(leg["windings"][j][1]);
            add(ai, aj, yw(i, j));
            add(ai, bj, -yw(i, j));
            add(bi, aj, -yw(i, j));
            add(bi, bj, yw(i, j));
          }
      }
    for (const json& s : doc["sources"])
      for (std::size_t k = 0; k < s["pos"].size(); ++k) {
        EXPECT_EQ(s["neg"][k], "ground");
        known_[node(s["pos"][k])] = C(s["e_peak_v"][k][0].get<double>(), s["e_peak_v"][k][1].get<double>()) / std::sqrt(2.0);
      }
  }

  std::map<std::string, C> solve() const {
    std::vector<int> unknown;
    for (int i = 0; i < static_cast<int>(index_.size()); ++i)
      if (known_.count(i) == 0) unknown.push_back(i);
    const auto nu = static_cast<Eigen::Index>(unknown.size());
    Eigen::MatrixXcd a(nu, nu);
    Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nu);
    for (Eigen::Index i = 0; i < nu; ++i) {
      for (Eigen::Index j = 0; j < nu; ++j) a(i, j) = y_(unknown[static_cast<std::size_t>(i)], unknown[static_cast<std::size_t>(j)]);
      for (const auto& [k, e] : known_) rhs(i) -= y_(unknown[static_cast<std::size_t>(i)], k) * e;
    }
    const Eigen::VectorXcd v = a.partialPivLu().solve(rhs);
    std::map<std::string, C> out;
    for (const auto& [name, i] : index_) {
      const auto it = std::find(unknown.begin(), unknown.end(), i);
      out[name] = it == unknown.end() ? known_.at(i) : v(it - unknown.begin());
    }
    return out;
  }

 private:
  int node(const json& name) const {
    return name == "ground" ? -1 : index_.at(name.get<std::string>());
  }
  std::vector<int> nodes(const json& names) const {
    std::vector<int> out;
    for (const json& n : names) out.push_back(node(n));
    return out;
  }
  void add(int i, int j, C y) {
    if (i >= 0 && j >= 0) y_(i, j) += y;
  }
  void branch(int a, int b, C y) {
    add(a, a, y);
    add(b, b, y);
    add(a, b, -y);
    add(b, a, -y);
  }
  void stamp(const std::vector<int>& a, const std::vector<int>& b, const Eigen::MatrixXcd& m) {
    for (std::size_t i = 0; i < a.size(); ++i)
      for (std::size_t j = 0; j < b.size(); ++j) add(a[i], b[j], m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
  }

  double omega_;
  std::map<std::string, int> index_;
  Eigen::MatrixXcd y_;
  std::map<int, C> known_;
};

json ieee123_document() {
  std::ostringstream text;
  write_network_json(describe_network(ieee123_at_published_taps()), text);
  return json::parse(text.str());
}

struct Worst {
  double pu = 0.0;
  std::string where;
  int compared = 0;
};

// The document's solution against powerflow::solve of the feeder with constant-Z loads.
Worst against_the_power_flow(const json& doc) {
  const std::map<std::string, C> exported = JsonPhasorSolver(doc).solve();
  const powerflow::PowerFlowResult pf = powerflow::solve(ieee123_at_published_taps(), {.constant_impedance_loads = true});
  Worst w;
  for (const powerflow::NodeVoltage& v : pf.voltages) {
    const std::string name = v.bus + "." + std::to_string(v.node);
    const double d = std::abs(exported.at(name) - v.v_volt) / v.base_ln_volt;
    ++w.compared;
    if (d > w.pu) w.pu = d, w.where = name;
  }
  return w;
}

TEST(NetworkJson, PhasorSolveOfTheExportMatchesThePowerFlowOnEveryNodePhase) {
  const Worst w = against_the_power_flow(ieee123_document());
  // Both solve the same linear circuit with direct factorizations: only rounding remains.
  report("exported circuit vs powerflow --constant-impedance, every node-phase (pu)", w.pu, 1e-8, w.where);
  EXPECT_EQ(w.compared, 278);
  EXPECT_LT(w.pu, 1e-8) << w.where;
}

// Negative control: the same document with its switches at the breaker model's 1 mOhm (what
// the export wrote before) is far outside that tolerance.
TEST(NetworkJson, SwitchesAtTheBreakerResistanceWouldNotMatch) {
  json doc = ieee123_document();
  for (json& s : doc["switches"]) s["closed_r_ohm"] = 1e-3;
  const Worst w = against_the_power_flow(doc);
  report("switches at 1 mOhm: exported circuit vs powerflow (pu)", w.pu, 1e-4, w.where);
  EXPECT_GT(w.pu, 1e-4);
}

// The document's own statements: closed switches at the feeder's resistance (IEEE 123:
// 1e-3 ohm x 0.001), source internal nodes at the source's nominal voltage.
TEST(NetworkJson, SwitchesCarryTheFeedersResistanceAndSourceNodesTheSourcesBase) {
  const network::Network net = ieee123_at_published_taps();
  std::ostringstream text;
  write_network_json(describe_network(net), text);
  const json doc = json::parse(text.str());
  int switches = 0;
  for (const json& s : doc["switches"]) {
    EXPECT_NEAR(s["closed_r_ohm"].get<double>(), 1e-6, 1e-18) << s["name"];
    ++switches;
  }
  EXPECT_GT(switches, 0);
  int source_nodes = 0;
  for (const json& n : doc["nodes"]) {
    if (n["bus"] != "vsource.source") continue;
    EXPECT_NEAR(n["base_ln_v"].get<double>(), 4160.0 / std::sqrt(3.0), 1e-9);
    ++source_nodes;
  }
  EXPECT_EQ(source_nodes, 3);
}

}  // namespace
}  // namespace nmg::feeder::test
