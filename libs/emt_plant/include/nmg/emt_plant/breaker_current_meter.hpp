#pragma once
// What each breaker relay's overcurrent element reads: the RMS of each pole's fundamental
// current over the last cycle, as a digital relay's one-cycle (full-cycle Fourier) filter
// gives it (sliding_phasors.hpp).
#include <cstdint>
#include <vector>

#include "nmg/emt_plant/closing_monitor.hpp"
#include "nmg/emt_plant/sliding_phasors.hpp"

namespace nmg::emt_plant {

class BreakerCurrentMeter {
 public:
  BreakerCurrentMeter(const std::vector<BreakerPoles>& breakers, std::int64_t step_ns, double frequency_hz);

  // After each step; step_index is the simulation's (the angle reference is omega t).
  void after_step(std::int64_t step_index);
  // Per breaker (id - 1) and pole a, b, c: 3 values each; 0 for a pole the breaker lacks.
  void rms_a(std::vector<double>& out) const;

  struct Pole {
    const double* current_a = nullptr;
    std::size_t slot = 0;  // 3 * breaker index + phase - 1
  };

 private:
  std::vector<Pole> poles_;
  std::size_t breakers_;
  SlidingPhasors phasors_;  // one channel per pole
};

}  // namespace nmg::emt_plant
