#include "nmg/inverter/inverter_with_transformer.hpp"

#include <numbers>

namespace nmg::inverter {

InverterTransformerHandles add_inverter_with_transformer(emt::Circuit& c, GridFormingInverter& inv,
                                                         const std::string& name, const emt::Nodes<3>& hv_bus,
                                                         const StepUpTransformerParams& t) {
  InverterTransformerHandles h;
  h.hv_bus = hv_bus;
  h.lv_terminal = c.add_three_phase_bus(name + ".lv");
  h.inverter = &inv.attach(c, name, h.lv_terminal);
  emt::TransformerParameters<2> tp;
  tp.phases = 3;
  tp.rated_va = t.rated_va;
  tp.frequency_hz = inv.params().rating.frequency_hz;
  tp.windings[0] = {emt::WindingConnection::delta_ab, h.lv_terminal, emt::kGround, t.lv_ll_rms, 1.0, t.r_pu_per_winding};
  tp.windings[1] = {emt::WindingConnection::wye, hv_bus, emt::kGround, t.hv_ll_rms, 1.0, t.r_pu_per_winding};
  tp.x_pu = {t.x_pu};
  tp.x_magnetizing_pu = t.x_magnetizing_pu;
  h.transformer = &c.add<emt::Transformer<2>>(name + ".xfmr", tp);
  return h;
}

std::complex<double> step_up_ratio(const StepUpTransformerParams& t) {
  return std::polar(t.hv_ll_rms / t.lv_ll_rms, std::numbers::pi / 6.0);
}

}  // namespace nmg::inverter
