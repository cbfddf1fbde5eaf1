#pragma once
// Tie voltage matching: the voltage-matching half of an automatic synchronizer
// (ANSI 25A), added to the paper's scheme. The paper's Fig. 2 check holds each
// IBR's PCC within 1 % of V*, but a breaker lies up to two kilometres away
// across unbalanced laterals, so the two sides of a tie can differ by 4 % in
// positive sequence with both PCCs at V* (docs/results.md, closing records).
// Each IBR trims its own V* by a fraction u_i of nominal, from the voltages the
// plant measures on both sides of every open breaker of its MG:
//   du_i/dt = k/2 sum_b (V_far,b - V_own,b)   (per unit; both sides live, b open)
// Each side takes half of a mismatch, so the two trims of a tie close it with
// rate k times the tie's sensitivity to them (1 for two one-IBR islands); the
// MG graph is a tree (one breaker per MG pair), so every tie can be matched at
// once and the trims' common mode stays zero. |u_i| <= u_max. With no open,
// live tie left the trim decays to 0 with time constant release_s, so joined
// IBRs share Q around the same V* again. Discretization: exact for the hold.
//
// The trim enters V* of eq. (5) (the reference moves at once: no DAPI lag, as
// eq. (7)'s error V_i - V* is computed from the droop terms) and the Fig. 2
// voltage condition (the IBR must reach its matched V*); the relay's voltage
// check (relay_logic.h) then judges the tie itself.
#include <span>

namespace nmg::control {

struct TieVoltageMatchingParams {
  bool enabled = true;
  // 5/s: a one-IBR island's tie closes its mismatch with a 0.2 s time constant,
  // a few times slower than the inverter's voltage loop and faster than the
  // Fig. 2 dwell (1 s), so matching adds little to the time to close (chosen).
  double gain_per_s = 5.0;
  // 2.5 % of V* per side: two sides together cover 5 %, above the 4.2 % the
  // main job's worst tie needs, and a PCC within the trim plus Fig. 2's 1 %
  // stays inside ANSI C84.1 range A (+-5 %) (chosen).
  double max_trim_fraction = 0.025;
  double release_s = 1.0;  // chosen: a few dwell times shorter than the cascade's steps
  // A side below this has not been energized yet (black start): nothing to match.
  double live_side_pu = 0.5;
};

// One open breaker of this IBR's MG, as the plant measured its two sides (per unit).
struct TieSides {
  double own_pu = 0.0;
  double far_pu = 0.0;
};

// The trim h_s later. With enabled false it is 0.
double tie_trim_step(const TieVoltageMatchingParams& params, double trim_fraction,
                     std::span<const TieSides> open_ties, double h_s);

}  // namespace nmg::control
