#include "nmg/results/comtrade_record.h"

#include <algorithm>
#include <cmath>

#include "nmg/results/channels.h"
#include "nmg/results/scenario_ids.h"

namespace nmg::results {

namespace {

std::int64_t micros(double time_s) { return std::llround(time_s * 1e6); }

// One sample a plant row; the rate if the rows are evenly spaced in ticks.
double sample_rate_hz(const Table& plant, const Scenario& s) {
  if (plant.row_count() < 2) return 0;
  const Tick step = plant.tick(1) - plant.tick(0);
  for (std::size_t r = 2; r < plant.row_count(); ++r) {
    if (plant.tick(r) - plant.tick(r - 1) != step) return 0;
  }
  return 1e9 / static_cast<double>(step * s.time.control_period_ns);
}

void add_analog(ComtradeRecord& rec, const Table& plant, const IbrConfig& ibr) {
  for (Quantity q : kQuantities) {
    const auto ch = find_channel(plant, ibr.id, q);
    if (!ch) continue;
    ComtradeAnalog a{ibr_label(ibr) + " " + symbol_of(q), "", ibr_label(ibr), unit_of(q), {}};
    for (std::size_t r = 0; r < plant.row_count(); ++r) a.values.push_back(ch->value(plant, r));
    rec.analog.push_back(std::move(a));
  }
}

void add_breakers(ComtradeRecord& rec, const Table& plant, const Scenario& s) {
  const auto mask = plant.column("breakers_closed_mask");
  if (!mask) return;
  for (const BreakerConfig& b : s.breakers) {
    ComtradeDigital d{"BRK" + std::to_string(b.id) + " closed", "", breaker_label(b), {}, 0};
    for (std::size_t r = 0; r < plant.row_count(); ++r) d.values.push_back(mask_has_all(plant.at(r, *mask), {b.id}));
    rec.digital.push_back(std::move(d));
  }
}

// b<id>_closing_flagged: 1 from the tick of a flagged closing of the breaker
// (closings.csv) until the breaker next reads open in breakers_closed_mask
// after it has read closed (the row of the closing tick may still read open).
std::vector<int> closing_flagged(const Table& plant, std::size_t mask, std::uint16_t breaker_id,
                                 const std::vector<ClosingRecord>& closings) {
  std::vector<Tick> flagged_ticks;
  for (const ClosingRecord& c : closings) {
    if (c.breaker_id == breaker_id && c.flagged()) flagged_ticks.push_back(c.tick);
  }
  std::sort(flagged_ticks.begin(), flagged_ticks.end());
  std::vector<int> values;
  std::size_t next = 0;
  bool on = false, seen_closed = false;
  for (std::size_t r = 0; r < plant.row_count(); ++r) {
    const bool closed = mask_has_all(plant.at(r, mask), {breaker_id});
    for (; next < flagged_ticks.size() && plant.tick(r) >= flagged_ticks[next]; ++next) {
      on = true;
      seen_closed = false;
    }
    if (on && closed) seen_closed = true;
    if (on && !closed && seen_closed) on = false;
    values.push_back(on);
  }
  return values;
}

void add_closing_flags(ComtradeRecord& rec, const Table& plant, const Scenario& s,
                       const std::vector<ClosingRecord>& closings) {
  const auto mask = plant.column("breakers_closed_mask");
  if (!mask) return;
  for (const BreakerConfig& b : s.breakers) {
    rec.digital.push_back({"b" + std::to_string(b.id) + "_closing_flagged", "", breaker_label(b),
                           closing_flagged(plant, *mask, b.id, closings), 0});
  }
}

// The agent's flag at each plant row's tick (0 where the agent has no row).
void add_agent_flag(ComtradeRecord& rec, const Table& plant, const Table& agent, const IbrConfig& ibr,
                    const char* flag) {
  const auto col = agent.column(flag);
  if (!col) return;
  ComtradeDigital d{ibr_label(ibr) + " " + flag, "", ibr_label(ibr), {}, 0};
  for (std::size_t r = 0; r < plant.row_count(); ++r) {
    const auto ar = agent.row_of_tick(plant.tick(r));
    d.values.push_back(ar && agent.at(*ar, *col) > 0.5);
  }
  rec.digital.push_back(std::move(d));
}

std::int64_t trigger_us(const TimeById& closings, std::int64_t first_us) {
  std::optional<double> first;
  for (const auto& [id, t] : closings) {
    if (t && (!first || *t < *first)) first = t;
  }
  return first ? micros(*first) : first_us;
}

}  // namespace

ComtradeRecord comtrade_record(const RunTables& t, const Scenario& s, const TimeById& breaker_close_time_s,
                               double line_frequency_hz) {
  ComtradeRecord rec;
  rec.station_name = s.name;
  rec.device_id = "nmg";
  rec.line_frequency_hz = line_frequency_hz;
  rec.sample_rate_hz = sample_rate_hz(t.plant, s);
  for (std::size_t r = 0; r < t.plant.row_count(); ++r) rec.time_us.push_back(micros(t.plant.time_s(r)));
  rec.trigger_us = trigger_us(breaker_close_time_s, rec.time_us.empty() ? 0 : rec.time_us.front());
  for (const IbrConfig& i : s.ibrs) add_analog(rec, t.plant, i);
  add_breakers(rec, t.plant, s);
  add_closing_flags(rec, t.plant, s, t.closings);
  for (const IbrConfig& i : s.ibrs) {
    if (const Table* agent = t.agent(i.id)) {
      add_agent_flag(rec, t.plant, *agent, i, "sync");
      add_agent_flag(rec, t.plant, *agent, i, "sync_local");
    }
  }
  return rec;
}

}  // namespace nmg::results
