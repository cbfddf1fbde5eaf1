#pragma once
// The voltage on each side of every breaker, as the potential transformers of a synchronizing
// relay (ANSI 25/25A) see it: the one-cycle fundamental of each pole's voltage on both sides
// (sliding_phasors.hpp), reduced per side to the magnitude a synchronizer matches:
//   three poles: |V1| / V_nom, V1 the positive-sequence phasor;
//   fewer poles: the mean of the poles' |V| / V_nom;
// and, for three poles, the side's unbalance V2/V1 (complex), which the agents'
// unbalance matching reads.
// What the agents' tie voltage matching and the relays' voltage check read
// (ClockData::breaker_side_v_pu, docs/control.md "Tie voltage matching").
#include <array>
#include <complex>
#include <cstdint>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/emt_plant/closing_monitor.hpp"
#include "nmg/emt_plant/sliding_phasors.hpp"

namespace nmg::emt_plant {

class TieVoltageMeter {
 public:
  TieVoltageMeter(std::vector<BreakerPoles> breakers, std::int64_t step_ns, double frequency_hz);

  // After each EMT step.
  void after_step(const emt::Simulation& sim);
  // Per breaker (id - 1) two values: side a (mg_a's), side b, per unit of nominal.
  void side_v_pu(std::vector<double>& out) const;
  // Per breaker four values: side a's V2/V1 (real, imaginary), then side b's; 0 below three poles.
  void side_unbalance(std::vector<double>& out) const;

 private:
  double side_pu(std::size_t breaker, std::size_t first_channel) const;
  std::complex<double> side_unbalance(std::size_t breaker, std::size_t first_channel) const;
  // The three poles' phasors of a three-pole side, in pole order a, b, c (unscaled sums).
  std::array<std::complex<double>, 3> pole_phasors(std::size_t breaker, std::size_t first_channel) const;

  std::vector<BreakerPoles> breakers_;
  std::vector<std::size_t> first_channel_;  // per breaker (before channels_: filled by its initializer)
  std::vector<emt::NodeIndex> channels_;    // per breaker, per pole: side a, then per pole: side b
  SlidingPhasors phasors_;
};

}  // namespace nmg::emt_plant
