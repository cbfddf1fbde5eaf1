#include "nmg/emt_plant/breaker_current_meter.hpp"

#include <cmath>
#include <numbers>

namespace nmg::emt_plant {
namespace {

std::vector<BreakerCurrentMeter::Pole> poles_of(const std::vector<BreakerPoles>& breakers) {
  std::vector<BreakerCurrentMeter::Pole> out;
  for (std::size_t b = 0; b < breakers.size(); ++b)
    for (std::size_t p = 0; p < breakers[b].phase.size(); ++p)
      out.push_back({breakers[b].pole_current_a + p, 3 * b + static_cast<std::size_t>(breakers[b].phase[p] - 1)});
  return out;
}

}  // namespace

BreakerCurrentMeter::BreakerCurrentMeter(const std::vector<BreakerPoles>& breakers, std::int64_t step_ns,
                                         double frequency_hz)
    : poles_(poles_of(breakers)),
      breakers_(breakers.size()),
      phasors_(poles_.size(), static_cast<std::size_t>(samples_per_cycle(step_ns, frequency_hz)),
               2.0 * std::numbers::pi * frequency_hz * static_cast<double>(step_ns) * 1e-9) {}

void BreakerCurrentMeter::after_step(std::int64_t step_index) {
  phasors_.begin_step(step_index);
  for (std::size_t k = 0; k < poles_.size(); ++k) phasors_.push(k, *poles_[k].current_a);
  phasors_.end_step();
}

void BreakerCurrentMeter::rms_a(std::vector<double>& out) const {
  out.assign(3 * breakers_, 0.0);
  // |X| = (2/N) |sum|, peak; RMS = |X| / sqrt 2.
  const double scale = std::numbers::sqrt2 / static_cast<double>(phasors_.cycle());
  for (std::size_t k = 0; k < poles_.size(); ++k) out[poles_[k].slot] = std::abs(phasors_.sum(k)) * scale;
}

}  // namespace nmg::emt_plant
