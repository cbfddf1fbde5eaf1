#pragma once
// The plant's per-tick exchange times, summarized in bounded memory: a run of
// any length keeps a fixed histogram (for the whole run's median and p99) and
// one window of samples (for each simulated minute's median), not every
// sample. Kept whole, an hour's 324 324 ticks grew the plant by 2.6 MB.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace nmg {

class ExchangeStats {
 public:
  // Bins per decade of the histogram: a quantile is reported as its bin's
  // geometric middle, within 0.12 % of the exact sample quantile.
  static constexpr int kBinsPerDecade = 1000;
  static constexpr int kDecades = 12;  // 1 ns to 1000 s

  // Windows of `window_samples` samples (a simulated minute's ticks); memory
  // for `max_windows` medians is reserved, so add() does not allocate before then.
  ExchangeStats(std::size_t window_samples, std::size_t max_windows);

  void add(std::int64_t ns);
  std::size_t count() const { return count_; }
  // The q-quantile (0..1) as nmg::percentile picks it (the sample of rank
  // q (n - 1)), to the histogram's resolution; 0 without samples.
  std::int64_t quantile(double q) const;
  // The median of each window, the last one possibly partial.
  std::vector<std::int64_t> window_medians() const;

 private:
  static int bin_of(std::int64_t ns);
  static std::int64_t value_of(int bin);
  void close_window();

  std::array<std::uint64_t, kBinsPerDecade * kDecades> bins_{};
  std::size_t count_ = 0;
  std::size_t window_samples_;
  std::vector<std::int64_t> window_;
  std::vector<std::int64_t> medians_;
};

}  // namespace nmg
