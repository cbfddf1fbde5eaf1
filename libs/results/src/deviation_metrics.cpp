#include "nmg/results/deviation_metrics.h"

#include <cmath>

namespace nmg::results {

std::optional<double> max_deviation(const Table& plant, const std::vector<std::uint16_t>& ibr_ids, Quantity q,
                                    double nominal, double base, RowRange rows) {
  MaxTracker max;
  for (std::uint16_t id : ibr_ids) {
    const std::optional<Channel> ch = find_channel(plant, id, q);
    if (!ch) return std::nullopt;
    for (std::size_t r = rows.begin; r < rows.end; ++r) max.add(std::abs(ch->value(plant, r) - nominal) / base);
  }
  return max.result();
}

}  // namespace nmg::results
