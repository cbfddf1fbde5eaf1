#include "nmg/network/transformer_conventions.hpp"

#include <cmath>

namespace nmg::network {
namespace {
const double kSqrt3 = std::sqrt(3.0);
}  // namespace

double winding_leg_voltage_v(const Transformer& t, std::size_t w) {
  const Winding& wd = t.windings[w];
  return (wd.connection == Connection::wye && t.phases > 1) ? wd.kv_rated * 1e3 / kSqrt3 : wd.kv_rated * 1e3;
}

DeltaLegs delta_legs(const Transformer& t, std::size_t w) {
  const Winding& me = t.windings[w];
  const Winding& other = t.windings[1 - w];
  if (me.connection != Connection::delta || other.connection != Connection::wye) return DeltaLegs::ab_bc_ca;
  const std::size_t high = t.windings[0].kv_rated >= t.windings[1].kv_rated ? 0 : 1;
  return w == high ? DeltaLegs::ac_ba_cb : DeltaLegs::ab_bc_ca;
}

double winding_r_pu(const Transformer& t, std::size_t w) {
  const Winding& wd = t.windings[w];
  return wd.r_percent / 100.0 * t.windings[0].kva_rated / wd.kva_rated;
}

double leakage_r_pu(const Transformer& t) {
  const Winding& w1 = t.windings[0];
  const Winding& w2 = t.windings[1];
  return (w1.r_percent + w2.r_percent * w1.kva_rated / w2.kva_rated) / 100.0;
}

double leakage_x_pu(const Transformer& t) { return t.xhl_percent / 100.0; }

double antifloat_conductance_s(const Transformer& t, double leg_voltage_v, double s_phase_va) {
  return t.ppm_antifloat * 1e-6 / (2.0 * leg_voltage_v * leg_voltage_v / s_phase_va);
}

}  // namespace nmg::network
