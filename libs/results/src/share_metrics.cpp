#include "nmg/results/share_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace nmg::results {

namespace {

struct IbrShare {
  Channel measured;
  const Table* agent;
  std::size_t setpoint_index;
};

std::optional<std::vector<IbrShare>> share_inputs(const RunTables& t, const std::vector<std::uint16_t>& ibr_ids,
                                                  Quantity measured, std::string_view setpoint_column) {
  std::vector<IbrShare> out;
  for (std::uint16_t id : ibr_ids) {
    const std::optional<Channel> ch = find_channel(t.plant, id, measured);
    const Table* agent = t.agent(id);
    const auto set_col = agent ? agent->column(setpoint_column) : std::nullopt;
    if (!ch || !set_col) return std::nullopt;
    out.push_back({*ch, agent, *set_col});
  }
  return out;
}

std::vector<double> row_ratios(const Table& plant, std::size_t r, const std::vector<IbrShare>& ibrs,
                               double min_setpoint) {
  std::vector<double> ratios;
  for (const IbrShare& s : ibrs) {
    const auto agent_row = s.agent->row_of_tick(plant.tick(r));
    if (!agent_row) continue;
    const double setpoint = s.agent->at(*agent_row, s.setpoint_index);
    if (std::abs(setpoint) < min_setpoint) continue;  // NaN passes on, and makes the ratio NaN
    ratios.push_back(s.measured.value(plant, r) / setpoint);
  }
  return ratios;
}

}  // namespace

double ratio_spread(const std::vector<double>& ratios) {
  const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
  const double mean = std::accumulate(ratios.begin(), ratios.end(), 0.0) / static_cast<double>(ratios.size());
  const bool any_nan = std::any_of(ratios.begin(), ratios.end(), [](double v) { return std::isnan(v); });
  if (any_nan) return std::numeric_limits<double>::quiet_NaN();
  return (*hi - *lo) / std::abs(mean);
}

std::optional<double> share_error(const RunTables& t, const std::vector<std::uint16_t>& ibr_ids, Quantity measured,
                                  std::string_view setpoint_column, double min_setpoint, RowRange rows) {
  const auto ibrs = share_inputs(t, ibr_ids, measured, setpoint_column);
  if (!ibrs) return std::nullopt;
  MaxTracker max;
  for (std::size_t r = rows.begin; r < rows.end; ++r) {
    const std::vector<double> ratios = row_ratios(t.plant, r, *ibrs, min_setpoint);
    if (!ratios.empty()) max.add(ratio_spread(ratios));
  }
  return max.result();
}

}  // namespace nmg::results
