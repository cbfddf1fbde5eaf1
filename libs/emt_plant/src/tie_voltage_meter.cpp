#include "nmg/emt_plant/tie_voltage_meter.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace nmg::emt_plant {
namespace {

std::vector<emt::NodeIndex> channels_of(const std::vector<BreakerPoles>& breakers, std::vector<std::size_t>& first) {
  std::vector<emt::NodeIndex> out;
  for (const BreakerPoles& b : breakers) {
    first.push_back(out.size());
    out.insert(out.end(), b.side_a.begin(), b.side_a.end());
    out.insert(out.end(), b.side_b.begin(), b.side_b.end());
  }
  return out;
}

}  // namespace

TieVoltageMeter::TieVoltageMeter(std::vector<BreakerPoles> breakers, std::int64_t step_ns, double frequency_hz)
    : breakers_(std::move(breakers)),
      channels_(channels_of(breakers_, first_channel_)),
      phasors_(channels_.size(), static_cast<std::size_t>(samples_per_cycle(step_ns, frequency_hz)),
               2.0 * std::numbers::pi * frequency_hz * static_cast<double>(step_ns) * 1e-9) {}

void TieVoltageMeter::after_step(const emt::Simulation& sim) {
  phasors_.begin_step(sim.step_index());
  for (std::size_t c = 0; c < channels_.size(); ++c) phasors_.push(c, sim.node_voltage_v(channels_[c]));
  phasors_.end_step();
}

std::array<std::complex<double>, 3> TieVoltageMeter::pole_phasors(std::size_t breaker,
                                                                   std::size_t first_channel) const {
  const BreakerPoles& b = breakers_[breaker];
  std::array<std::complex<double>, 3> v;
  for (std::size_t p = 0; p < 3; ++p) v[static_cast<std::size_t>(b.phase[p] - 1)] = phasors_.sum(first_channel + p);
  return v;
}

double TieVoltageMeter::side_pu(std::size_t breaker, std::size_t first_channel) const {
  const BreakerPoles& b = breakers_[breaker];
  const double to_peak = 2.0 / static_cast<double>(phasors_.cycle());
  if (b.phase.size() == 3)
    return std::abs(positive_sequence(pole_phasors(breaker, first_channel))) * to_peak / b.nominal_peak_v.front();
  double sum = 0.0;
  for (std::size_t p = 0; p < b.phase.size(); ++p)
    sum += std::abs(phasors_.sum(first_channel + p)) * to_peak / b.nominal_peak_v[p];
  return b.phase.empty() ? 0.0 : sum / static_cast<double>(b.phase.size());
}

std::complex<double> TieVoltageMeter::side_unbalance(std::size_t breaker, std::size_t first_channel) const {
  if (breakers_[breaker].phase.size() != 3) return {};
  const std::array<std::complex<double>, 3> v = pole_phasors(breaker, first_channel);
  const std::complex<double> v1 = positive_sequence(v);
  return std::abs(v1) > 0.0 ? negative_sequence(v) / v1 : std::complex<double>{};
}

void TieVoltageMeter::side_unbalance(std::vector<double>& out) const {
  out.assign(4 * breakers_.size(), 0.0);
  for (std::size_t b = 0; b < breakers_.size(); ++b) {
    const std::complex<double> a = side_unbalance(b, first_channel_[b]);
    const std::complex<double> z = side_unbalance(b, first_channel_[b] + breakers_[b].phase.size());
    out[4 * b] = a.real();
    out[4 * b + 1] = a.imag();
    out[4 * b + 2] = z.real();
    out[4 * b + 3] = z.imag();
  }
}

void TieVoltageMeter::side_v_pu(std::vector<double>& out) const {
  out.assign(2 * breakers_.size(), 0.0);
  for (std::size_t b = 0; b < breakers_.size(); ++b) {
    const std::size_t poles = breakers_[b].phase.size();
    out[2 * b] = side_pu(b, first_channel_[b]);
    out[2 * b + 1] = side_pu(b, first_channel_[b] + poles);
  }
}

}  // namespace nmg::emt_plant
