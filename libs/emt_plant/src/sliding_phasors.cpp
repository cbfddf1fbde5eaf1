#include "nmg/emt_plant/sliding_phasors.hpp"

#include <cmath>
#include <numbers>

namespace nmg::emt_plant {

SlidingPhasors::SlidingPhasors(std::size_t channels, std::size_t cycle, double omega_step_rad)
    : channels_(channels),
      cycle_(cycle),
      omega_step_rad_(omega_step_rad),
      ring_(channels * cycle, 0.0),
      sums_(channels, 0.0) {}

void SlidingPhasors::begin_step(std::int64_t step_index) {
  rotation_ =
      std::polar(1.0, -std::remainder(omega_step_rad_ * static_cast<double>(step_index), 2.0 * std::numbers::pi));
}

}  // namespace nmg::emt_plant
