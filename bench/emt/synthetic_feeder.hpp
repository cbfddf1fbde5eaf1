#pragma once
// A synthetic radial three-phase feeder of about the size of the IEEE 123-bus one:
// 130 buses x 3 phases, coupled 3x3 pi sections (IEEE 123 config 1), unbalanced
// grounded-wye loads, six three-phase breakers on branches, an ideal source at the root.

#include <memory>
#include <vector>

#include "nmg/emt/breaker.hpp"
#include "nmg/emt/simulation.hpp"

namespace nmg::emt::bench {

struct SyntheticFeeder {
  std::unique_ptr<Simulation> sim;
  std::vector<Breaker<3>*> breakers;
};

SyntheticFeeder make_synthetic_feeder(int buses, double step_s,
                                      SwitchingDamping damping = SwitchingDamping::critical_damping_adjustment);

}  // namespace nmg::emt::bench
