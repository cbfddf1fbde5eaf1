#include "nmg/emt_plant/served_load.hpp"

#include <algorithm>
#include <stdexcept>

#include "nmg/feeder/nmg_network.hpp"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/powerflow/powerflow.hpp"

namespace nmg::emt_plant {
namespace {

// The stub stands for the inverter's regulated voltage: at the filter capacitor, the
// grid-side inductor lies between it and the slot's 480 V bus.
feeder::SlotOptions inverter_stubs(const EmtPlantConfig& config) {
  feeder::SlotOptions slot = config.slot;
  slot.stub_sources = true;
  slot.stub_pu = 1.0;  // V* = 480 sqrt(2)/sqrt(3) V peak (Table II) is 1 pu on the 480 V side
  if (config.inverter.pcc == inverter::PccPoint::filter_capacitor) {
    const inverter::LclFilterSi f = config.inverter.filter_si();
    slot.stub_x_ohm = config.inverter.rating.omega_rad_s() * f.l_g_h;
    slot.stub_r_ohm = f.r_g_ohm;
  }
  return slot;
}

double min_phase_pu(const powerflow::PowerFlowResult& pf, const std::string& bus) {
  double v = 1e300;
  for (int phase : {1, 2, 3}) v = std::min(v, pf.at(bus, phase).magnitude_pu());
  return v;
}

}  // namespace

std::vector<ServedLoad> islanded_served_load(const EmtPlantConfig& config) {
  config.validate();
  network::Network feeder = network::read_opendss(config.feeder_master_file);
  network::set_regulator_taps(feeder, config.regulator_taps);
  feeder::NmgLayout islanded = config.layout;
  for (feeder::InterMgBreaker& b : islanded.breakers) b.closed = false;
  const feeder::NmgNetwork nmg = feeder::build_nmg_network(std::move(feeder), islanded, inverter_stubs(config));

  powerflow::SolveOptions options;
  options.constant_impedance_loads = true;  // the EMT plant's load model
  const powerflow::PowerFlowResult pf = powerflow::solve(nmg.network, options);

  std::vector<ServedLoad> out;
  for (const IbrPlacement& p : config.ibrs) {
    const std::string source = feeder::slot_name(p.microgrid);
    const auto it = std::find_if(pf.sources.begin(), pf.sources.end(),
                                 [&](const powerflow::SourcePower& s) { return s.name == source; });
    if (it == pf.sources.end()) throw std::runtime_error("served load: no inverter source for microgrid " + p.microgrid);
    const std::string pcc = network::to_lower(nmg.layout.microgrid(p.microgrid).pcc_bus);
    out.push_back({p.ibr_id, p.microgrid, it->emf_va.real(), it->emf_va.imag(), min_phase_pu(pf, pcc)});
  }
  return out;
}

}  // namespace nmg::emt_plant
