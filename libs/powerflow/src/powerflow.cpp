#include "nmg/powerflow/powerflow.hpp"

#include "klu_solver.hpp"
#include "nodal_model.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/powerflow/load_models.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace nmg::powerflow {
namespace {

using detail::Complex;

Complex at(const std::vector<Complex>& v, int i) { return i < 0 ? Complex{} : v[static_cast<std::size_t>(i)]; }

}  // namespace

double NodeVoltage::magnitude_pu() const { return base_ln_volt > 0.0 ? std::abs(v_volt) / base_ln_volt : 0.0; }
double NodeVoltage::angle_deg() const { return std::arg(v_volt) * 180.0 / std::numbers::pi; }

const NodeVoltage& PowerFlowResult::at(const std::string& bus, int node) const {
  const std::string key = network::to_lower(bus);
  for (const NodeVoltage& v : voltages)
    if (v.bus == key && v.node == node) return v;
  throw std::out_of_range("no node " + bus + "." + std::to_string(node) + " in the power-flow result");
}

PowerFlowResult solve(const network::Network& network, const SolveOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const detail::NodalModel model = detail::build_nodal_model(network, options.constant_impedance_loads);
  const auto& y = model.y;
  const auto n = static_cast<std::size_t>(y.rows());
  detail::KluComplex lu(y, detail::kNodalMinRcond);

  // Start from the loads at their rated admittance, then correct for their own models.
  std::vector<Complex> v = model.source_current;
  lu.solve(v);
  PowerFlowResult result;
  std::vector<Complex> rhs(n);
  for (int iteration = 1;; ++iteration) {
    rhs = model.source_current;
    for (const detail::LoadTerm& t : model.loads) {
      const Complex across = at(v, t.from) - at(v, t.to);
      const Complex correction = load_piece_current(*t.load, t.s_va, t.v_rated_v, across) - t.y_nominal * across;
      if (t.from >= 0) rhs[static_cast<std::size_t>(t.from)] -= correction;
      if (t.to >= 0) rhs[static_cast<std::size_t>(t.to)] += correction;
    }
    lu.solve(rhs);
    double change = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d = std::abs(rhs[i] - v[i]) / model.nodes[i].base_ln_volt;
      if (!std::isfinite(d)) throw std::runtime_error("power flow produced a non-finite voltage");
      change = std::max(change, d);
    }
    v.swap(rhs);
    result.iterations = iteration;
    result.last_change_pu = change;
    if (change < options.tolerance_pu) break;
    if (iteration >= options.max_iterations)
      throw std::runtime_error("power flow did not converge in " + std::to_string(options.max_iterations) +
                               " iterations (last change " + std::to_string(change) + " pu)");
  }

  for (std::size_t b = 0; b < network.buses.size(); ++b) {
    const network::Bus& bus = network.buses[b];
    for (int node : bus.nodes) {
      NodeVoltage nv{bus.name, node, {}, bus.base_kv_ll * 1e3 / std::sqrt(3.0), model.bus_energized[b]};
      if (nv.energized) nv.v_volt = v[static_cast<std::size_t>(model.index.at({b, node}))];
      result.voltages.push_back(nv);
    }
  }
  // Power the sources deliver: V conj(I), with I = Y_source (E - V) = Norton current - Y_source V.
  for (const network::VoltageSource& s : network.sources) {
    const Eigen::MatrixXcd ys = s.z_ohm.inverse();
    const std::size_t bus = static_cast<std::size_t>(
        std::find_if(network.buses.begin(), network.buses.end(), [&](const network::Bus& x) { return x.name == s.terminal.bus; }) -
        network.buses.begin());
    Eigen::VectorXcd vt(static_cast<Eigen::Index>(s.terminal.nodes.size()));
    for (std::size_t k = 0; k < s.terminal.nodes.size(); ++k)
      vt(static_cast<Eigen::Index>(k)) = s.terminal.nodes[k] == 0 ? Complex{} : v[static_cast<std::size_t>(model.index.at({bus, s.terminal.nodes[k]}))];
    const double e_volt = s.pu * s.base_kv_ll * 1e3 / (vt.size() == 1 ? 1.0 : std::sqrt(3.0));
    Eigen::VectorXcd e(vt.size());
    for (Eigen::Index k = 0; k < vt.size(); ++k)
      e(k) = std::polar(e_volt, (s.angle_deg - 360.0 / static_cast<double>(vt.size()) * static_cast<double>(k)) * std::numbers::pi / 180.0);
    const Eigen::VectorXcd current = ys * (e - vt);
    SourcePower sp{s.name, {}, {}};
    for (Eigen::Index k = 0; k < vt.size(); ++k) {
      sp.terminal_va += vt(k) * std::conj(current(k));
      sp.emf_va += e(k) * std::conj(current(k));
    }
    result.source_power_va += sp.terminal_va;
    result.sources.push_back(std::move(sp));
  }
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

PowerFlowResult run_powerflow(const PowerFlowOptions& options) {
  network::Network net = network::read_opendss(options.feeder);
  network::set_regulator_taps(net, options.taps);
  return solve(net, options.solve);
}

}  // namespace nmg::powerflow
