#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "nmg/core/exchange_stats.h"
#include "nmg/core/percentile.h"

namespace nmg {
namespace {

// Exchange-like times: log-normal around 1 ms, a tail to tens of ms.
std::vector<std::int64_t> sample(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::lognormal_distribution<double> d(std::log(1.0e6), 0.6);
  std::vector<std::int64_t> v(n);
  for (auto& x : v) x = static_cast<std::int64_t>(d(rng));
  return v;
}

TEST(ExchangeStats, QuantilesMatchTheExactOnesToTheHistogramsResolution) {
  const std::vector<std::int64_t> v = sample(100'000, 7);
  ExchangeStats s(5405, 20);
  for (auto x : v) s.add(x);
  EXPECT_EQ(s.count(), v.size());
  for (double q : {0.0, 0.01, 0.5, 0.9, 0.99, 1.0}) {
    const double exact = static_cast<double>(percentile(v, q));
    EXPECT_NEAR(static_cast<double>(s.quantile(q)), exact, 0.0012 * exact + 1.0) << q;
  }
}

TEST(ExchangeStats, EachWindowsMedianIsExact) {
  const std::vector<std::int64_t> v = sample(12'345, 3);
  const std::size_t w = 5000;
  ExchangeStats s(w, 3);
  for (auto x : v) s.add(x);
  const std::vector<std::int64_t> medians = s.window_medians();
  ASSERT_EQ(medians.size(), 3u);  // two full windows and the partial third
  for (std::size_t k = 0; k < medians.size(); ++k) {
    const auto first = v.begin() + static_cast<std::ptrdiff_t>(k * w);
    const auto last = v.begin() + static_cast<std::ptrdiff_t>(std::min(v.size(), (k + 1) * w));
    EXPECT_EQ(medians[k], percentile({first, last}, 0.5)) << k;
  }
}

TEST(ExchangeStats, WithoutSamplesEverythingIsZeroOrEmpty) {
  const ExchangeStats s(60, 1);
  EXPECT_EQ(s.quantile(0.5), 0);
  EXPECT_TRUE(s.window_medians().empty());
}

}  // namespace
}  // namespace nmg
