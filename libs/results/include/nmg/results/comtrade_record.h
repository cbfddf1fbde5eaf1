#pragma once
// The run as a COMTRADE record (IEEE C37.111-1999): the plant's analog
// channels (P, Q, f, V, theta of each IBR, in SI units: whatever the plant
// records) and digital channels (each breaker's state from the plant's
// breakers_closed_mask; whether its last closing was flagged in
// closings.csv, until it opens; each agent's sync and sync_local where
// recorded; a tick an agent did not record reads 0), one sample per plant row.
#include <cstdint>
#include <string>
#include <vector>

#include "nmg/results/first_times.h"
#include "nmg/results/run_tables.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results {

struct ComtradeAnalog {
  std::string id, phase, component, unit;
  std::vector<double> values;  // one per sample; NaN: missing
};

struct ComtradeDigital {
  std::string id, phase, component;
  std::vector<int> values;  // 0 or 1, one per sample
  int normal_state = 0;
};

struct ComtradeRecord {
  std::string station_name, device_id;
  double line_frequency_hz = 60.0;
  double sample_rate_hz = 0;           // 0: irregular sampling, the time stamps rule
  std::vector<std::int64_t> time_us;   // simulated time of each sample
  std::int64_t trigger_us = 0;         // the first breaker closing, else the first sample
  std::vector<ComtradeAnalog> analog;
  std::vector<ComtradeDigital> digital;
};

ComtradeRecord comtrade_record(const RunTables& t, const Scenario& s, const TimeById& breaker_close_time_s,
                               double line_frequency_hz);

}  // namespace nmg::results
