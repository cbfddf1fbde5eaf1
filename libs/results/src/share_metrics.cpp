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

// Every IBR's channel of the quantity; null if one is not recorded.
std::optional<std::vector<Channel>> channels_of(const Table& plant, const std::vector<std::uint16_t>& ibr_ids,
                                                Quantity measured) {
  std::vector<Channel> out;
  for (std::uint16_t id : ibr_ids) {
    const std::optional<Channel> ch = find_channel(plant, id, measured);
    if (!ch) return std::nullopt;
    out.push_back(*ch);
  }
  return out;
}

// The mean over `rows` of row_value(the IBRs' values at the row, scaled).
template <typename RowValue>
std::optional<double> window_mean(const Table& plant, const std::vector<std::uint16_t>& ibr_ids, Quantity measured,
                                  const std::vector<double>& scale, RowRange rows, RowValue row_value) {
  const auto channels = channels_of(plant, ibr_ids, measured);
  if (!channels || channels->empty() || rows.empty()) return std::nullopt;
  std::vector<double> values(channels->size());
  double sum = 0;
  for (std::size_t r = rows.begin; r < rows.end; ++r) {
    for (std::size_t i = 0; i < values.size(); ++i) values[i] = scale[i] * (*channels)[i].value(plant, r);
    sum += row_value(values);  // a NaN stays NaN
  }
  return sum / static_cast<double>(rows.end - rows.begin);
}

bool any_nan(const std::vector<double>& values) {
  return std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); });
}

}  // namespace

double ratio_spread(const std::vector<double>& ratios) {
  const auto [lo, hi] = std::minmax_element(ratios.begin(), ratios.end());
  const double mean = std::accumulate(ratios.begin(), ratios.end(), 0.0) / static_cast<double>(ratios.size());
  if (any_nan(ratios)) return std::numeric_limits<double>::quiet_NaN();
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

double per_unit_spread(const std::vector<double>& per_unit) {
  if (any_nan(per_unit)) return std::numeric_limits<double>::quiet_NaN();
  const auto [lo, hi] = std::minmax_element(per_unit.begin(), per_unit.end());
  return *hi - *lo;
}

double circulating(const std::vector<double>& values) {
  double sum_abs = 0, sum = 0;
  for (double v : values) {
    sum_abs += std::abs(v);
    sum += v;
  }
  return (sum_abs - std::abs(sum)) / 2;
}

std::optional<double> rated_share_error(const Table& plant, const std::vector<IbrConfig>& ibrs, Quantity measured,
                                        RowRange rows) {
  std::vector<std::uint16_t> ids;
  std::vector<double> per_rating;
  for (const IbrConfig& i : ibrs) {
    ids.push_back(i.id);
    per_rating.push_back(1.0 / i.rating_va);
  }
  return window_mean(plant, ids, measured, per_rating, rows, per_unit_spread);
}

std::optional<double> circulating_power(const Table& plant, const std::vector<std::uint16_t>& ibr_ids,
                                        Quantity measured, RowRange rows) {
  return window_mean(plant, ibr_ids, measured, std::vector<double>(ibr_ids.size(), 1.0), rows, circulating);
}

}  // namespace nmg::results
