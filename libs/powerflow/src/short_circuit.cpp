#include "nmg/powerflow/short_circuit.hpp"

#include "fault_currents.hpp"
#include "thevenin_equivalents.hpp"
#include "nmg/network/opendss_reader.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>
#include <utility>

namespace nmg::powerflow {
namespace {

using Complex = std::complex<double>;

// Nodes of each bus that a line, transformer or source touches.
std::set<std::pair<std::string, int>> connected_nodes(const network::Network& net) {
  std::set<std::pair<std::string, int>> used;
  auto add = [&](const network::Terminal& t) {
    for (int node : t.nodes) used.insert({t.bus, node});
  };
  for (const network::Line& l : net.lines) {
    add(l.from);
    add(l.to);
  }
  for (const network::Transformer& t : net.transformers)
    for (const network::Winding& w : t.windings) add(w.terminal);
  for (const network::VoltageSource& s : net.sources) add(s.terminal);
  return used;
}

// The faults of one bus, given its phase nodes (a subset of 1, 2, 3, ascending).
std::vector<std::pair<FaultKind, std::vector<int>>> faults_of(const std::vector<int>& phases) {
  std::vector<std::pair<FaultKind, std::vector<int>>> out;
  auto has = [&](int p) { return std::find(phases.begin(), phases.end(), p) != phases.end(); };
  if (phases.size() == 3) out.push_back({FaultKind::three_phase, {1, 2, 3}});
  for (const auto& [p, q] : {std::pair{1, 2}, std::pair{2, 3}, std::pair{3, 1}})
    if (has(p) && has(q)) out.push_back({FaultKind::line_to_line, {p, q}});
  for (int p : phases) out.push_back({FaultKind::line_to_ground, {p}});
  return out;
}

}  // namespace

Complex positive_sequence_a(const BusFault& fault) {
  if (fault.kind != FaultKind::three_phase || fault.current_a.size() != 3)
    throw std::invalid_argument("positive sequence of a fault that is not three-phase");
  const Complex a = std::polar(1.0, 2.0 * std::numbers::pi / 3.0);
  return (fault.current_a[0] + a * fault.current_a[1] + a * a * fault.current_a[2]) / 3.0;
}

network::Network short_circuit_network(const network::Network& network) {
  network::Network net = network;
  net.loads.clear();
  net.capacitors.clear();
  const auto used = connected_nodes(net);
  for (network::Bus& bus : net.buses)
    std::erase_if(bus.nodes, [&](int node) { return !used.contains({bus.name, node}); });
  return net;
}

ShortCircuitResult short_circuit_study(const network::Network& network, const ShortCircuitOptions& options) {
  if (!(options.r_fault_ohm >= 0.0) || !std::isfinite(options.r_fault_ohm))
    throw std::invalid_argument("fault resistance must be a finite number >= 0 ohm, not " +
                                std::to_string(options.r_fault_ohm));
  const auto start = std::chrono::steady_clock::now();
  const network::Network net = short_circuit_network(network);
  detail::TheveninEquivalents thevenin(net);
  ShortCircuitResult result;
  for (std::size_t b = 0; b < net.buses.size(); ++b) {
    if (!thevenin.model().bus_energized[b]) continue;
    const network::Bus& bus = net.buses[b];
    std::vector<int> phases;
    for (int node : bus.nodes)
      if (node >= 1 && node <= 3) phases.push_back(node);
    if (phases.empty()) continue;
    ++result.buses_studied;
    std::vector<int> unknowns;
    for (int p : phases) unknowns.push_back(thevenin.unknown(b, p));
    const Eigen::MatrixXcd z = thevenin.impedance_ohm(unknowns);
    const Eigen::VectorXcd v = thevenin.open_circuit_volt(unknowns);
    for (auto& [kind, nodes] : faults_of(phases)) {
      // Positions of the faulted nodes among the bus's phases.
      std::vector<Eigen::Index> at;
      for (int node : nodes)
        at.push_back(std::find(phases.begin(), phases.end(), node) - phases.begin());
      Eigen::VectorXcd i_f;
      try {
        i_f = detail::fault_currents(z(at, at), v(at), kind == FaultKind::line_to_ground, options.r_fault_ohm);
      } catch (const std::runtime_error& e) {
        throw std::runtime_error("fault at bus " + bus.name + ": " + e.what());
      }
      result.faults.push_back({bus.name, kind, nodes, std::vector<Complex>(i_f.begin(), i_f.end())});
    }
  }
  result.solve_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

ShortCircuitResult run_faultstudy(const FaultStudyOptions& options) {
  network::Network net = network::read_opendss(options.feeder);
  network::set_regulator_taps(net, options.taps);
  return short_circuit_study(net, options.study);
}

}  // namespace nmg::powerflow
