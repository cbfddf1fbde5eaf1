#include "nmg/feeder/nmg_network.hpp"

#include "nmg/emt/breaker.hpp"
#include "nmg/feeder/layout_check.hpp"
#include "nmg/feeder/network_edits.hpp"

namespace nmg::feeder {
namespace {

Microgrid& microgrid(NmgLayout& layout, const std::string& name) {
  return const_cast<Microgrid&>(std::as_const(layout).microgrid(name));
}

}  // namespace

NmgNetwork build_nmg_network(network::Network feeder, const NmgLayout& requested, const SlotOptions& slots) {
  check_nmg_layout(feeder, requested);
  NmgNetwork out{std::move(feeder), lower_cased(requested)};
  network::Network& net = out.network;
  for (const InterMgBreaker& b : out.layout.breakers) {
    if (b.series_on_line.empty()) {
      set_switch_closed(net, b.switch_line, b.closed);
      continue;
    }
    // The new bus sits between the breaker and the line, on the line's side: it is energized
    // from mg_b when the breaker is open, so it belongs to mg_b.
    const std::string bus = insert_series_breaker(net, b.series_on_line, b.switch_line, b.bus_a,
                                                  emt::BreakerParameters{}.closed_r_ohm, b.closed);
    microgrid(out.layout, b.mg_b).buses.push_back(bus);
  }
  for (const TieSwitch& t : out.layout.ties) {
    land_tie_on_bus(net, t.switch_line, t.bus_a);
    land_tie_on_bus(net, t.switch_line, t.bus_b);
    set_switch_closed(net, t.switch_line, t.closed);
  }
  if (out.layout.grid_switch_series_on_line.empty()) {
    set_switch_closed(net, out.layout.grid_switch, out.layout.grid_switch_closed);
  } else {
    // The new bus is on the line's side, energized from the microgrid at the line's far end.
    const network::Line* host = net.find_line(out.layout.grid_switch_series_on_line);
    const std::string& at = out.layout.grid_switch_at_bus;
    const std::string far = host->from.bus == at ? host->to.bus : host->from.bus;
    const std::string bus = insert_series_breaker(net, out.layout.grid_switch_series_on_line, out.layout.grid_switch,
                                                  at, emt::BreakerParameters{}.closed_r_ohm, out.layout.grid_switch_closed);
    microgrid(out.layout, out.layout.microgrid_of_bus(far)->name).buses.push_back(bus);
  }
  for (Microgrid& mg : out.layout.microgrids) {
    add_inverter_slot(net, mg, slots);
    mg.buses.push_back(slot_name(mg.name));
  }
  return out;
}

}  // namespace nmg::feeder
