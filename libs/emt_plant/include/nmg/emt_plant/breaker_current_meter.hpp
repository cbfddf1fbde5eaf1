#pragma once
// What each breaker relay's overcurrent element reads: the RMS of each pole's fundamental
// current over the last cycle, as a digital relay's one-cycle (full-cycle Fourier) filter
// gives it. A sliding DFT at the nominal frequency: per step one complex product in and one
// out per pole, from buffers sized at construction (no allocation).
#include <complex>
#include <cstdint>
#include <vector>

#include "nmg/emt_plant/closing_monitor.hpp"

namespace nmg::emt_plant {

class BreakerCurrentMeter {
 public:
  BreakerCurrentMeter(const std::vector<BreakerPoles>& breakers, std::int64_t step_ns, double frequency_hz);

  // After each step; step_index is the simulation's (the angle reference is omega t).
  void after_step(std::int64_t step_index);
  // Per breaker (id - 1) and pole a, b, c: 3 values each; 0 for a pole the breaker lacks.
  void rms_a(std::vector<double>& out) const;

 private:
  struct Pole {
    const double* current_a = nullptr;
    std::size_t slot = 0;  // 3 * breaker index + phase - 1
  };
  std::vector<Pole> poles_;
  std::size_t breakers_;
  std::size_t cycle_;
  double omega_step_rad_;
  std::vector<std::complex<double>> ring_;  // per pole, the last cycle's x_k exp(-j omega t_k)
  std::vector<std::complex<double>> sums_;  // per pole
  std::size_t next_ = 0;
};

}  // namespace nmg::emt_plant
