#include "plant_test_support.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numbers>

#include "nmg/emt/phasor.hpp"
#include "nmg/feeder/describe_network.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/scenario/layout_loader.h"

namespace nmg::emt_plant::test {

EmtPlantConfig test_config() {
  EmtPlantConfig c;
  c.feeder_master_file = kFeederFile;
  c.use_layout(load_nmg_layout(std::string(NMG_SOURCE_DIR) + "/configs/ieee123/nmg7_layout.yaml"));
  return c;
}

void apply_fixed_references(EmtPlantModel& plant, const std::map<std::uint16_t, double>& delta_rad) {
  for (const IbrPlacement& p : plant.ibrs()) {
    const auto it = delta_rad.find(p.ibr_id);
    plant.apply_command({.ibr_id = p.ibr_id,
                         .omega_rad_s = kNominalOmega_rad_s,
                         .v_peak_v = plant.inverter(p.ibr_id).params().rating.v_peak_v(),
                         .delta_rad = it == delta_rad.end() ? 0.0 : it->second});
  }
}

void run_for(EmtPlantModel& plant, double seconds) {
  const SimTimeNs end = plant.time_ns() + static_cast<SimTimeNs>(std::llround(seconds * 1e9));
  while (plant.time_ns() < end) plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns);
}

std::map<std::uint16_t, IbrAverages> average_over_cycles(EmtPlantModel& plant, int cycles) {
  const emt::Simulation& sim = plant.simulation();
  const SimTimeNs step_ns = std::llround(sim.step_s() * 1e9);
  const int steps = static_cast<int>(std::llround(cycles / 60.0 / sim.step_s()));
  std::vector<emt::NodeIndex> nodes;  // per IBR: capacitor a, b, c, PCC a, b, c
  for (const IbrPlacement& p : plant.ibrs()) {
    for (emt::NodeIndex n : plant.inverter(p.ibr_id).handles().filter_nodes) nodes.push_back(n);
    for (emt::NodeIndex n : plant.slot(p.ibr_id).pcc_nodes) nodes.push_back(n);
  }
  std::vector<std::vector<double>> samples(nodes.size(), std::vector<double>(static_cast<std::size_t>(steps)));
  std::map<std::uint16_t, IbrAverages> out;
  const double first_sample_s = sim.time_s() + sim.step_s();
  for (int k = 0; k < steps; ++k) {
    plant.advance(plant.time_ns(), plant.time_ns() + step_ns);
    for (std::size_t n = 0; n < nodes.size(); ++n) samples[n][static_cast<std::size_t>(k)] = sim.node_voltage_v(nodes[n]);
    for (const IbrPlacement& p : plant.ibrs()) {
      const inverter::Measurements& m = plant.inverter(p.ibr_id).measurements();
      IbrAverages& a = out[p.ibr_id];
      a.p_w += m.p_w / steps;
      a.f_hz += m.frequency_hz / steps;
      a.f_min_hz = std::min(a.f_min_hz, m.frequency_hz);
      a.f_max_hz = std::max(a.f_max_hz, m.frequency_hz);
    }
  }
  std::size_t n = 0;
  for (const IbrPlacement& p : plant.ibrs()) {
    IbrAverages& a = out[p.ibr_id];
    for (Phasors3* v : {&a.capacitor_v, &a.pcc_v})
      for (std::complex<double>& ph : *v) ph = emt::fundamental_phasor(samples[n++], first_sample_s, sim.step_s(), 60.0);
  }
  return out;
}

namespace {

// Three single-phase sources (EMF = base_kv_ll for one phase) on the slot's 480 V bus.
void replace_by_measured_sources(network::Network& net, const std::string& slot, const Phasors3& v_peak,
                                 std::complex<double> z_ohm) {
  const network::VoltageSource stub = *std::find_if(net.sources.begin(), net.sources.end(),
                                                    [&](const network::VoltageSource& s) { return s.name == slot; });
  std::erase_if(net.sources, [&](const network::VoltageSource& s) { return s.name == slot; });
  for (int k = 0; k < 3; ++k) {
    network::VoltageSource s;
    s.name = slot + ".ph" + std::to_string(k + 1);
    s.terminal = {stub.terminal.bus, {stub.terminal.nodes[static_cast<std::size_t>(k)]}};
    s.base_kv_ll = std::abs(v_peak[static_cast<std::size_t>(k)]) / std::numbers::sqrt2 / 1e3;
    s.pu = 1.0;
    s.angle_deg = std::arg(v_peak[static_cast<std::size_t>(k)]) * 180.0 / std::numbers::pi;
    s.z_ohm = Eigen::MatrixXcd::Constant(1, 1, z_ohm);
    net.sources.push_back(s);
  }
}

}  // namespace

PhasorAnswer phasor_answer(const EmtPlantModel& plant, const std::map<std::uint16_t, IbrAverages>& measured,
                           const std::vector<std::string>& closed_breakers, const EmtPlantConfig& config) {
  network::Network feeder = network::read_opendss(config.feeder_master_file);
  network::set_regulator_taps(feeder, config.regulator_taps);
  feeder::NmgLayout layout = config.layout;
  for (feeder::InterMgBreaker& b : layout.breakers)
    b.closed = std::find(closed_breakers.begin(), closed_breakers.end(), b.name) != closed_breakers.end();
  feeder::SlotOptions slot = config.slot;
  slot.stub_sources = true;  // placeholders, replaced below
  feeder::NmgNetwork nmg = feeder::build_nmg_network(std::move(feeder), layout, slot);

  const inverter::LclFilterSi lcl = config.inverter.filter_si();
  const std::complex<double> z_g(lcl.r_g_ohm, kNominalOmega_rad_s * lcl.l_g_h);
  for (const IbrPlacement& p : plant.ibrs())
    replace_by_measured_sources(nmg.network, feeder::slot_name(p.microgrid), measured.at(p.ibr_id).capacitor_v, z_g);

  PhasorAnswer out;
  out.flow = powerflow::solve(feeder::phasor_equivalent_network(nmg.network), {.constant_impedance_loads = true});
  for (const IbrPlacement& p : plant.ibrs()) {
    const std::string bus = feeder::slot_name(p.microgrid);
    double p_w = 0.0;
    for (int k = 0; k < 3; ++k) {
      const std::complex<double> e = measured.at(p.ibr_id).capacitor_v[static_cast<std::size_t>(k)] / std::numbers::sqrt2;
      const std::complex<double> v = out.flow.at(bus, k + 1).v_volt;
      p_w += (e * std::conj((e - v) / z_g)).real();
    }
    out.p_w[p.ibr_id] = p_w;
  }
  return out;
}

Phasors3 sequence_components(const Phasors3& abc) {
  const std::complex<double> a = std::polar(1.0, 2.0 * std::numbers::pi / 3.0);
  return {(abc[0] + abc[1] + abc[2]) / 3.0, (abc[0] + a * abc[1] + a * a * abc[2]) / 3.0,
          (abc[0] + a * a * abc[1] + a * abc[2]) / 3.0};
}

void report(const std::string& what, double measured, const std::string& tolerance) {
  std::cout << "[ measured ] " << what << ": " << measured << " (tolerance " << tolerance << ")\n";
}

}  // namespace nmg::emt_plant::test
