#include "nmg/emt_plant/breaker_current_meter.hpp"

#include <cmath>
#include <numbers>

namespace nmg::emt_plant {

BreakerCurrentMeter::BreakerCurrentMeter(const std::vector<BreakerPoles>& breakers, std::int64_t step_ns,
                                         double frequency_hz)
    : breakers_(breakers.size()),
      cycle_(static_cast<std::size_t>(samples_per_cycle(step_ns, frequency_hz))),
      omega_step_rad_(2.0 * std::numbers::pi * frequency_hz * static_cast<double>(step_ns) * 1e-9) {
  for (std::size_t b = 0; b < breakers.size(); ++b)
    for (std::size_t p = 0; p < breakers[b].phase.size(); ++p)
      poles_.push_back({breakers[b].pole_current_a + p, 3 * b + static_cast<std::size_t>(breakers[b].phase[p] - 1)});
  ring_.assign(poles_.size() * cycle_, 0.0);
  sums_.assign(poles_.size(), 0.0);
}

void BreakerCurrentMeter::after_step(std::int64_t step_index) {
  const std::complex<double> rotation =
      std::polar(1.0, -std::remainder(omega_step_rad_ * static_cast<double>(step_index), 2.0 * std::numbers::pi));
  for (std::size_t k = 0; k < poles_.size(); ++k) {
    std::complex<double>& oldest = ring_[k * cycle_ + next_];
    const std::complex<double> newest = *poles_[k].current_a * rotation;
    sums_[k] += newest - oldest;
    oldest = newest;
  }
  next_ = (next_ + 1) % cycle_;
}

void BreakerCurrentMeter::rms_a(std::vector<double>& out) const {
  out.assign(3 * breakers_, 0.0);
  // |X| = (2/N) |sum|, peak; RMS = |X| / sqrt 2.
  const double scale = std::numbers::sqrt2 / static_cast<double>(cycle_);
  for (std::size_t k = 0; k < poles_.size(); ++k) out[poles_[k].slot] = std::abs(sums_[k]) * scale;
}

}  // namespace nmg::emt_plant
