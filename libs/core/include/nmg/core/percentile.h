#pragma once
// The q-quantile (0..1) of a sample by nth_element (the sample is taken by value).
#include <algorithm>
#include <cstdint>
#include <vector>

namespace nmg {

inline std::int64_t percentile(std::vector<std::int64_t> v, double q) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(q * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace nmg
