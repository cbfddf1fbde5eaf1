#include "nmg/sweep/sweep_values.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace nmg::sweep {

std::string value_text(double v) {
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::vector<std::string> range_values(double from, double to, double step, std::size_t max_count) {
  if (!(step > 0)) throw std::invalid_argument("step must be positive");
  if (!(to >= from)) throw std::invalid_argument("`to` must not be below `from`");
  // Each value from its index, so the rounding of a step does not accumulate.
  const double span = (to - from) / step;
  if (span + 1 > static_cast<double>(max_count))
    throw std::invalid_argument("more than " + std::to_string(max_count) + " values");
  const auto n = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(value_text(from + static_cast<double>(i) * step));
  return out;
}

namespace {

std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

std::vector<std::string> sample_values(std::size_t count, double min, double max, std::uint64_t seed) {
  if (!(max >= min)) throw std::invalid_argument("`max` must not be below `min`");
  std::uint64_t state = seed;
  std::vector<std::string> out;
  for (std::size_t i = 0; i < count; ++i) {
    const double u = static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
    out.push_back(value_text(min + u * (max - min)));
  }
  return out;
}

}  // namespace nmg::sweep
