#pragma once
// The values of one varied field written as a range or as random samples,
// as the text a scenario holds. Pure.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace nmg::sweep {

// A number as a person writes it, without binary noise: 0.3, not 0.30000000000000004 (%.12g).
std::string value_text(double v);

// from, from + step, ... up to `to` (included when it lies on the grid, to 1e-9 of a step).
// std::invalid_argument if step <= 0, to < from, or more than max_count values.
std::vector<std::string> range_values(double from, double to, double step, std::size_t max_count = 100000);

// `count` values drawn uniformly from [min, max) by splitmix64 from `seed`: the
// same on every machine and compiler (std::uniform_real_distribution is not).
std::vector<std::string> sample_values(std::size_t count, double min, double max, std::uint64_t seed);

}  // namespace nmg::sweep
