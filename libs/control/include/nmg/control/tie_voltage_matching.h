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
//
// Matching |V1| leaves each pole's difference to the sides' negative and zero
// sequences: on the main job's 72-76 tie the sides' V2/V1 differ by 4.8 %, so
// one pole stood 4.3 % apart with |V1| matched, past IEEE 1547's 3 %. The same
// law therefore also matches the complex unbalance u = V2/V1 of each side:
//   dn_i/dt = k/2 sum_b (u_far,b - u_own,b),   |n_i| <= n_max,
// n_i the negative-sequence reference (as V2/V1) the IBR asks of its inverter
// at its PCC. With V1 and V2 matched a pole differs by the zero-sequence
// difference only, which a three-wire inverter behind a delta winding cannot
// change (1.2 % on that tie). u is taken against each side's own V1, so it
// does not rotate with the slip between the sides.
#include <complex>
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
  // Unbalance matching, with the same gain and release (an addition, on with enabled).
  bool match_unbalance = true;
  // 3 % V2/V1 per side: two sides cover 6 %, above the 4.8 % the main job's
  // worst tie needs, and 3 % is ANSI C84.1 Annex D's limit of supply unbalance (chosen).
  double max_unbalance_trim = 0.03;
};

// One open breaker of this IBR's MG, as the plant measured its two sides:
// |V1| per unit of nominal, and the unbalance V2/V1 (0 from a plant that does not measure it).
struct TieSides {
  double own_pu = 0.0;
  double far_pu = 0.0;
  std::complex<double> own_unbalance{};
  std::complex<double> far_unbalance{};
};

// The trim h_s later. With enabled false it is 0.
double tie_trim_step(const TieVoltageMatchingParams& params, double trim_fraction,
                     std::span<const TieSides> open_ties, double h_s);

// The negative-sequence reference (V2/V1) h_s later. With enabled or match_unbalance false it is 0.
std::complex<double> tie_unbalance_step(const TieVoltageMatchingParams& params, std::complex<double> reference,
                                        std::span<const TieSides> open_ties, double h_s);

}  // namespace nmg::control
