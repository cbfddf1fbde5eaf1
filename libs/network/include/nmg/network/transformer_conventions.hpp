#pragma once
// OpenDSS's conventions for a two-winding Transformer, interpreted here once for both of its
// readers: the phasor nodal model (libs/powerflow) and the EMT circuit description (libs/feeder).

#include <cstddef>

#include "nmg/network/network.hpp"

namespace nmg::network {

/// Voltage across one leg of winding w, in volts: OpenDSS's kV is line-to-line for a 2-3 phase
/// wye (leg = kV / sqrt 3) and the winding voltage otherwise (a delta leg, a single phase).
double winding_leg_voltage_v(const Transformer& t, std::size_t w);

/// The conductors a 3-phase delta winding's legs join.
enum class DeltaLegs {
  ab_bc_ca,  // leg k from phase k to k+1
  ac_ba_cb,  // leg k from phase k to k-1
};
/// OpenDSS's default (ANSI, LeadLag=Lag): a-b, b-c, c-a, except on the high-voltage side of a
/// delta-wye, a-c, b-a, c-b, so that the low side lags the high side by 30 degrees. The high
/// side is the winding of higher kV (winding 1 on a tie). Meaningful for a delta winding only.
DeltaLegs delta_legs(const Transformer& t, std::size_t w);

/// OpenDSS gives %r on each winding's own kVA base, XHL on winding 1's (the transformer's base).
/// Winding w's resistance in per unit of winding 1's kVA base (the EMT's per-winding r).
double winding_r_pu(const Transformer& t, std::size_t w);
/// Both windings' resistance together, in per unit of winding 1's kVA base (the phasor model's
/// series r of the per-phase leakage impedance).
double leakage_r_pu(const Transformer& t);
/// XHL in per unit of winding 1's kVA base.
double leakage_x_pu(const Transformer& t);

/// OpenDSS's anti-floating device: a conductance of ppm x 1e-6 / (2 Zbase), Zbase = leg voltage^2
/// / per-phase power, from both ends of every winding leg to ground, so that an ungrounded
/// winding still has a reference.
double antifloat_conductance_s(const Transformer& t, double leg_voltage_v, double s_phase_va);

}  // namespace nmg::network
