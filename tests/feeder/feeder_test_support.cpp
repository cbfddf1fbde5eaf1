#include "feeder_test_support.hpp"

#include <iostream>

#include "nmg/emt/phasor.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/scenario/layout_loader.h"

namespace nmg::feeder::test {

network::Network ieee123_at_published_taps() {
  network::Network net = network::read_opendss(kFeederFile);
  network::set_regulator_taps(net, network::ieee123_published_taps());
  return net;
}

NmgLayout ieee123_nmg7_layout() {
  return load_nmg_layout((std::filesystem::path(NMG_SOURCE_DIR) / "configs" / "ieee123" / "nmg7_layout.yaml").string());
}

std::vector<std::complex<double>> run_and_take_phasors(emt::Simulation& sim, int steps) {
  const auto nodes = static_cast<std::size_t>(sim.circuit().node_count());
  std::vector<std::vector<double>> samples(nodes, std::vector<double>(static_cast<std::size_t>(steps)));
  const double first_sample_s = sim.time_s() + sim.step_s();
  for (int k = 0; k < steps; ++k) {
    sim.step();
    for (std::size_t n = 0; n < nodes; ++n) samples[n][static_cast<std::size_t>(k)] = sim.solution()[n];
  }
  std::vector<std::complex<double>> phasors;
  for (const std::vector<double>& s : samples)
    phasors.push_back(emt::fundamental_phasor(s, first_sample_s, sim.step_s(), 60.0));
  return phasors;
}

Deviation worst_deviation(const CircuitDescription& circuit, const std::vector<std::complex<double>>& got,
                          const std::vector<std::complex<double>>& want) {
  Deviation d;
  for (std::size_t n = 0; n < circuit.nodes().size(); ++n) {
    if (circuit.nodes()[n].base_ln_v <= 0.0) continue;  // a source's internal node
    const double e = std::abs(got[n] - want[n]) / std::abs(want[n]);
    ++d.nodes;
    if (e > d.worst || !std::isfinite(e)) {
      d.worst = e;
      d.where = circuit.nodes()[n].name();
    }
  }
  return d;
}

void report(const std::string& what, double measured, double tolerance, const std::string& where) {
  std::cout << "[ measured ] " << what << ": " << measured << (where.empty() ? "" : " at " + where) << " (tolerance "
            << tolerance << ")\n";
}

}  // namespace nmg::feeder::test
