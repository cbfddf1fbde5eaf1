#include "nmg/emt_plant/plant_circuit.hpp"

#include <algorithm>

#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"

namespace nmg::emt_plant {
namespace {

double step_s(const EmtPlantConfig& c) { return static_cast<double>(c.emt_step_ns) * 1e-9; }

const feeder::InverterSlot& slot_of(const std::vector<feeder::InverterSlot>& slots, const std::string& mg) {
  const auto it = std::find_if(slots.begin(), slots.end(), [&](const feeder::InverterSlot& s) { return s.microgrid == mg; });
  if (it == slots.end()) throw std::invalid_argument("EMT plant: no inverter slot for microgrid " + mg);
  return *it;
}

}  // namespace

PlantCircuit build_plant_circuit(const EmtPlantConfig& config) {
  config.validate();
  network::Network feeder = network::read_opendss(config.feeder_master_file);
  network::set_regulator_taps(feeder, config.regulator_taps);
  feeder::SlotOptions slot = config.slot;
  slot.stub_sources = false;  // the inverters take the slots
  feeder::NmgNetwork nmg = feeder::build_nmg_network(std::move(feeder), config.layout, slot);
  feeder::AssembledCircuit circuit = feeder::build_emt_circuit(nmg.network);
  const std::vector<feeder::InverterSlot> all_slots = feeder::inverter_slots(circuit, nmg.layout);

  PlantCircuit out{std::move(nmg), std::move(circuit), {}, {}, {}, {}};
  for (const IbrPlacement& p : config.ibrs) {
    const feeder::InverterSlot& s = slot_of(all_slots, p.microgrid);
    auto inv = std::make_unique<inverter::GridFormingInverter>(config.inverter, step_s(config));
    inv->attach(out.circuit.circuit, "ibr" + std::to_string(p.ibr_id), s.lv_nodes);
    inv->set_model(config.bridge);
    out.slots.push_back(s);
    out.inverters.push_back(std::move(inv));
  }
  for (const std::string& name : config.breaker_ids)
    out.breakers.push_back(&out.circuit.switch_named(out.nmg.layout.breaker(name).switch_line));
  out.shorts = ShortCircuits(out.circuit, config.shorts, config.fault_points, config.emt_step_ns);
  return out;
}

}  // namespace nmg::emt_plant
