#include "nmg/emt_plant/short_circuit_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace nmg::emt_plant {

ShortCircuitMonitor::ShortCircuitMonitor(const ShortCircuits& shorts, std::vector<BridgeCurrent> bridges,
                                         int samples_per_cycle)
    : shorts_(shorts), bridges_(std::move(bridges)), cycle_(static_cast<std::size_t>(std::max(samples_per_cycle, 1))) {
  records_.resize(shorts.size());
  for (Record& r : records_) {
    r.squares.assign(3 * cycle_, 0.0);
    r.ibr_squares.assign(3 * bridges_.size() * cycle_, 0.0);
  }
}

// A fault point takes one on-demand short after another: each is measured afresh.
void ShortCircuitMonitor::start(Record& r) const {
  r.m = sim::ShortMeasurement{};
  std::fill(r.squares.begin(), r.squares.end(), 0.0);
  std::fill(r.ibr_squares.begin(), r.ibr_squares.end(), 0.0);
  r.next = 0;
  r.samples = 0;
}

// At clearing: the RMS of the last cycle the short was on (or of all of it, if shorter).
void ShortCircuitMonitor::finish(Record& r) const {
  const auto n = static_cast<double>(std::min<std::int64_t>(r.samples, static_cast<std::int64_t>(cycle_)));
  const auto rms_of = [&](const std::vector<double>& ring, std::size_t channel) {
    const auto first = ring.begin() + static_cast<std::ptrdiff_t>(channel * cycle_);
    return std::sqrt(std::accumulate(first, first + static_cast<std::ptrdiff_t>(cycle_), 0.0) / n);
  };
  for (std::size_t p = 0; p < 3; ++p)
    if (!std::isnan(r.m.peak_current_a[p])) r.m.rms_current_a[p] = rms_of(r.squares, p);
  for (std::size_t b = 0; b < bridges_.size(); ++b) {
    for (std::size_t p = 0; p < 3; ++p) {
      const double pu = rms_of(r.ibr_squares, 3 * b + p) / (bridges_[b].rated_peak_a / std::sqrt(2.0));
      if (std::isnan(r.m.ibr_rms_current_pu) || pu > r.m.ibr_rms_current_pu) {
        r.m.ibr_rms_current_pu = pu;
        r.m.ibr_rms_id = bridges_[b].ibr_id;
      }
    }
  }
}

void ShortCircuitMonitor::after_step() {
  for (std::size_t k = 0; k < records_.size(); ++k) {
    Record& r = records_[k];
    const bool active = shorts_.active(k);
    if (active && !r.was_active) start(r);
    if (active) sample(k, r);
    if (r.was_active && !active) finish(r);
    r.was_active = active;
  }
}

void ShortCircuitMonitor::sample(std::size_t k, Record& r) {
  const std::array<double, 3> i = shorts_.current_a(k);
  for (std::size_t p = 0; p < 3; ++p) {
    if (!shorts_.faulted(k, p)) continue;
    const double previous = std::isnan(r.m.peak_current_a[p]) ? 0.0 : r.m.peak_current_a[p];
    r.m.peak_current_a[p] = std::max(previous, std::abs(i[p]));
    r.squares[p * cycle_ + r.next] = i[p] * i[p];
  }
  for (std::size_t b = 0; b < bridges_.size(); ++b)
    for (std::size_t p = 0; p < 3; ++p) {
      const double i_b = (*bridges_[b].current_a)[static_cast<Eigen::Index>(p)];
      r.ibr_squares[(3 * b + p) * cycle_ + r.next] = i_b * i_b;
    }
  r.next = (r.next + 1) % cycle_;
  ++r.samples;
  for (const BridgeCurrent& b : bridges_) {
    const double pu = b.current_a->cwiseAbs().maxCoeff() / b.rated_peak_a;
    if (std::isnan(r.m.ibr_peak_current_pu) || pu > r.m.ibr_peak_current_pu) {
      r.m.ibr_peak_current_pu = pu;
      r.m.ibr_id = b.ibr_id;
    }
  }
}

}  // namespace nmg::emt_plant
