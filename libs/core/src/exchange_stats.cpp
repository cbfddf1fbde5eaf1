#include "nmg/core/exchange_stats.h"

#include <algorithm>
#include <cmath>

#include "nmg/core/percentile.h"

namespace nmg {

ExchangeStats::ExchangeStats(std::size_t window_samples, std::size_t max_windows)
    : window_samples_(std::max<std::size_t>(1, window_samples)) {
  window_.reserve(window_samples_);
  medians_.reserve(max_windows);
}

int ExchangeStats::bin_of(std::int64_t ns) {
  if (ns <= 1) return 0;
  const int bin = static_cast<int>(std::log10(static_cast<double>(ns)) * kBinsPerDecade);
  return std::min(bin, kBinsPerDecade * kDecades - 1);
}

std::int64_t ExchangeStats::value_of(int bin) {
  return std::llround(std::pow(10.0, (bin + 0.5) / kBinsPerDecade));
}

void ExchangeStats::add(std::int64_t ns) {
  ++bins_[static_cast<std::size_t>(bin_of(ns))];
  ++count_;
  window_.push_back(ns);
  if (window_.size() == window_samples_) close_window();
}

void ExchangeStats::close_window() {
  // In place: the window is cleared anyway, and nth_element does not allocate.
  const auto mid = window_.begin() + static_cast<std::ptrdiff_t>((window_.size() - 1) / 2);
  std::nth_element(window_.begin(), mid, window_.end());
  medians_.push_back(*mid);
  window_.clear();
}

std::int64_t ExchangeStats::quantile(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1));
  std::uint64_t below = 0;
  for (std::size_t b = 0; b < bins_.size(); ++b) {
    below += bins_[b];
    if (below > rank) return value_of(static_cast<int>(b));
  }
  return value_of(static_cast<int>(bins_.size()) - 1);
}

std::vector<std::int64_t> ExchangeStats::window_medians() const {
  std::vector<std::int64_t> out = medians_;
  if (!window_.empty()) out.push_back(percentile(window_, 0.5));
  return out;
}

}  // namespace nmg
