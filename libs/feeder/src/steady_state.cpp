#include "nmg/feeder/steady_state.hpp"

#include <numbers>
#include <stdexcept>

namespace nmg::feeder {

std::vector<std::complex<double>> steady_state_phasors(const CircuitDescription& circuit,
                                                       const powerflow::PowerFlowResult& solution) {
  std::vector<bool> is_source_node(circuit.nodes().size(), false);
  std::vector<std::complex<double>> v(circuit.nodes().size());
  for (const SourceSpec& s : circuit.sources)
    for (std::size_t k = 0; k < s.pos.size(); ++k) {
      const auto n = static_cast<std::size_t>(s.pos[k]);
      is_source_node[n] = true;
      v[n] = s.e_peak_v(static_cast<Eigen::Index>(k));
    }
  for (std::size_t n = 0; n < v.size(); ++n) {
    if (is_source_node[n]) continue;
    const NodeSpec& node = circuit.nodes()[n];
    try {
      v[n] = std::numbers::sqrt2 * solution.at(node.bus, node.phase).v_volt;
    } catch (const std::out_of_range&) {
      throw std::invalid_argument("steady_state_phasors: the power flow has no node " + node.name());
    }
  }
  return v;
}

}  // namespace nmg::feeder
