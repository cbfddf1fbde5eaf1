#pragma once
// The fundamental phasor of several channels over the last cycle, as a digital relay's
// one-cycle (full-cycle Fourier) filter gives it: a sliding DFT at the nominal frequency,
// per step one complex product in and one out per channel, from buffers sized at
// construction (no allocation). Shared by the breaker current and tie voltage meters.
//
//   SlidingPhasors f(channels, cycle, omega_step_rad);
//   each step:  f.begin_step(step_index); f.push(0, x0); ...; f.push(n-1, xn); f.end_step();
//   peak phasor of channel c: f.sum(c) * (2 / cycle)
#include <complex>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nmg::emt_plant {

class SlidingPhasors {
 public:
  SlidingPhasors(std::size_t channels, std::size_t cycle, double omega_step_rad);

  // The rotation exp(-j omega t_k) of this step (step_index is the simulation's).
  void begin_step(std::int64_t step_index);
  void push(std::size_t channel, double x) {
    std::complex<double>& oldest = ring_[next_ * channels_ + channel];
    const std::complex<double> newest = x * rotation_;
    sums_[channel] += newest - oldest;
    oldest = newest;
  }
  void end_step() { next_ = (next_ + 1) % cycle_; }

  // sum_k x_k exp(-j omega t_k) over the last cycle: the peak phasor times cycle / 2.
  const std::complex<double>& sum(std::size_t channel) const { return sums_[channel]; }
  std::size_t cycle() const { return cycle_; }

 private:
  std::size_t channels_;
  std::size_t cycle_;
  double omega_step_rad_;
  std::complex<double> rotation_ = 1.0;
  // The last cycle's x_k exp(-j omega t_k), step-major: one step's channels are contiguous, so
  // a step touches a few cache lines rather than one line (and page) per channel of a
  // ring of megabytes.
  std::vector<std::complex<double>> ring_;
  std::vector<std::complex<double>> sums_;  // per channel
  std::size_t next_ = 0;
};

}  // namespace nmg::emt_plant
