#include "nmg/results/first_times.h"

#include <cmath>

#include "nmg/core/process_id.h"

namespace nmg::results {

namespace {

template <typename RowTest>
std::optional<double> first_time_where(const Table& t, RowTest test) {
  for (std::size_t r = 0; r < t.row_count(); ++r) {
    if (test(r)) return t.time_s(r);
  }
  return std::nullopt;
}

bool flag_set(double v) { return v > 0.5; }  // recorded as 0 or 1; NaN is not set

// The mask as recorded (a whole number of ids), or nullopt if it is not one.
std::optional<IdMask> mask_of(double v) {
  if (!std::isfinite(v) || v < 0 || v != std::floor(v) || v >= 18446744073709551616.0) return std::nullopt;
  return static_cast<IdMask>(v);
}

}  // namespace

bool mask_has_all(double recorded_mask, const std::vector<std::uint16_t>& breaker_ids) {
  const std::optional<IdMask> m = mask_of(recorded_mask);
  if (!m) return false;
  for (std::uint16_t id : breaker_ids) {
    if (!mask_has(*m, id)) return false;
  }
  return true;
}

TimeById first_agent_flag_times(const RunTables& t, const std::vector<std::uint16_t>& ibr_ids,
                                std::string_view flag) {
  TimeById out;
  for (std::uint16_t id : ibr_ids) {
    const Table* agent = t.agent(id);
    const auto col = agent ? agent->column(flag) : std::nullopt;
    out[id] = col ? first_time_where(*agent, [&](std::size_t r) { return flag_set(agent->at(r, *col)); })
                  : std::nullopt;
  }
  return out;
}

TimeById breaker_close_times(const Table& plant, const std::vector<std::uint16_t>& breaker_ids) {
  TimeById out;
  const auto col = plant.column("breakers_closed_mask");
  for (std::uint16_t id : breaker_ids) {
    out[id] = col ? first_time_where(plant, [&](std::size_t r) { return mask_has_all(plant.at(r, *col), {id}); })
                  : std::nullopt;
  }
  return out;
}

std::optional<double> all_breakers_closed_time(const Table& plant, const std::vector<std::uint16_t>& breaker_ids) {
  const auto col = plant.column("breakers_closed_mask");
  if (!col || breaker_ids.empty()) return std::nullopt;
  return first_time_where(plant, [&](std::size_t r) { return mask_has_all(plant.at(r, *col), breaker_ids); });
}

}  // namespace nmg::results
