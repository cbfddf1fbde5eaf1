#include "nmg/emt/phasor.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace nmg::emt {

std::complex<double> fundamental_phasor(std::span<const double> samples, double first_sample_time_s, double step_s,
                                        double frequency_hz) {
  const double cycles = static_cast<double>(samples.size()) * step_s * frequency_hz;
  if (samples.empty() || cycles < 0.5 || std::abs(cycles - std::round(cycles)) > 1e-6) {
    throw std::invalid_argument("fundamental_phasor: the window must hold a whole number of cycles, got " +
                                std::to_string(cycles));
  }
  const double omega = 2.0 * std::numbers::pi * frequency_hz;
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const double t = first_sample_time_s + static_cast<double>(k) * step_s;
    sum += samples[k] * std::polar(1.0, -omega * t);
  }
  return 2.0 * sum / static_cast<double>(samples.size());
}

}  // namespace nmg::emt
