#include "nmg/feeder/inverter_slot.hpp"

#include <algorithm>
#include <stdexcept>

namespace nmg::feeder {

std::string slot_name(const std::string& microgrid) { return "ibr_" + network::to_lower(microgrid); }

void add_inverter_slot(network::Network& net, const Microgrid& mg, const SlotOptions& o) {
  const std::string& microgrid = mg.name;
  const SlotTransformer& x = mg.transformer;
  const std::string name = slot_name(microgrid), pcc = network::to_lower(mg.pcc_bus);
  const network::Bus* bus = net.find_bus(pcc);
  if (bus == nullptr) throw std::invalid_argument("microgrid " + microgrid + ": PCC bus " + pcc + " is not in the network");
  for (int phase : {1, 2, 3})
    if (std::find(bus->nodes.begin(), bus->nodes.end(), phase) == bus->nodes.end()) {
      throw std::invalid_argument("microgrid " + microgrid + ": PCC bus " + pcc + " has no phase " + std::to_string(phase));
    }
  if (net.find_bus(name) != nullptr) throw std::invalid_argument("microgrid " + microgrid + ": bus " + name + " exists already");

  net.buses.push_back({name, {1, 2, 3}, x.lv_kv});
  network::Transformer t;
  t.name = name;
  t.phases = 3;
  // Delta on the inverter's side (winding 1), grounded wye on the feeder's (winding 2).
  t.windings = {{{name, {1, 2, 3, 0}}, network::Connection::delta, x.lv_kv, mg.rating_kva, x.r_percent / 2.0, 1.0},
                {{pcc, {1, 2, 3, 0}}, network::Connection::wye, x.hv_kv, mg.rating_kva, x.r_percent / 2.0, 1.0}};
  t.xhl_percent = x.x_percent;
  t.ppm_antifloat = o.ppm_antifloat;
  t.bank = name;
  net.transformers.push_back(std::move(t));
  if (!o.stub_sources) return;
  network::VoltageSource s;
  s.name = name;
  s.terminal = {name, {1, 2, 3}};
  s.base_kv_ll = x.lv_kv;
  s.pu = o.stub_pu;
  s.angle_deg = o.stub_angle_deg;
  s.z_ohm = std::complex<double>(o.stub_r_ohm, o.stub_x_ohm) * Eigen::MatrixXcd::Identity(3, 3);
  net.sources.push_back(std::move(s));
}

std::vector<InverterSlot> inverter_slots(const AssembledCircuit& circuit, const NmgLayout& layout) {
  std::vector<InverterSlot> out;
  for (const Microgrid& mg : layout.microgrids) {
    const std::string name = slot_name(mg.name);
    InverterSlot slot{mg.name, network::to_lower(mg.pcc_bus), {}, {}, nullptr};
    for (int k = 0; k < 3; ++k) {
      slot.lv_nodes[static_cast<std::size_t>(k)] = circuit.node(name, k + 1);
      slot.pcc_nodes[static_cast<std::size_t>(k)] = circuit.node(slot.pcc_bus, k + 1);
    }
    for (std::size_t k = 0; k < circuit.description.sources.size(); ++k)
      if (circuit.description.sources[k].name == "vsource." + name) {
        slot.stub = std::get<emt::SinusoidalVoltageSource<3>*>(circuit.sources[k]);
      }
    out.push_back(slot);
  }
  return out;
}

}  // namespace nmg::feeder
