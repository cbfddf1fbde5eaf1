#pragma once
// The closing record of one breaker closing: what the plant measured across
// the breaker (closing_measurement.h), the microgrid cluster it joined, and
// its verdict against two sets of limits:
//   - IEEE 1547-2018 Table 5, by the aggregate rating of the DER in the
//     joined cluster: up to 500 kVA 0.3 Hz, 10 %, 20 deg; above 500 up to
//     1500 kVA 0.2 Hz, 5 %, 15 deg; above 1500 kVA 0.1 Hz, 3 %, 10 deg;
//   - what the paper's Table I implies across the breaker when both sides
//     pass it (each side within max_frequency_error_hz of f* and
//     max_voltage_error_percent of V*, so twice that apart; the phase-sum
//     limit bounds the angle between neighbours directly).
// Only measured figures are judged: a NaN (a model that cannot measure it)
// never fails a closing, and the row shows it as nan.
#include <cstdint>
#include <string>
#include <vector>

#include "nmg/core/sim_time.h"
#include "nmg/sim/closing_measurement.h"

namespace nmg::sim {

struct ClosingLimits {
  double max_slip_hz = 0.0;
  double max_voltage_diff_pct = 0.0;
  double max_angle_deg = 0.0;
};

// IEEE 1547-2018 Table 5 for DER of aggregate_rating_va joined by the closing.
ClosingLimits ieee1547_sync_limits(double aggregate_rating_va);

// Table I's per-IBR tolerances (f against f*, V against V*, the phase sum)
// as limits across a breaker whose two sides both pass them.
ClosingLimits table1_limits_across_breaker(double max_frequency_error_hz, double max_voltage_error_percent,
                                           double max_phase_sum_deg);

struct ClosingRecord {
  ClosingMeasurement measured;
  Tick tick = 0;  // the tick at whose start the breaker closed
  std::uint16_t mg_a = 0, mg_b = 0;
  double cluster_rating_va = 0.0;  // every IBR in the cluster the closing formed
  double inrush_ratio = ClosingMeasurement::kNotMeasured;   // peak / settled current
  double p_swing_max_w = ClosingMeasurement::kNotMeasured;  // worst IBR of the cluster
  ClosingLimits ieee1547;
  ClosingLimits table1;
  bool ieee1547_ok = true;
  bool table1_ok = true;
  std::vector<std::string> flags;  // e.g. "ieee1547:angle", "table1:slip"
  bool flagged() const { return !ieee1547_ok || !table1_ok; }
};

struct ClosingContext {
  std::uint16_t breaker_id = 0;
  Tick tick = 0;
  std::uint16_t mg_a = 0, mg_b = 0;
  double cluster_rating_va = 0.0;
  std::vector<std::uint16_t> cluster_ibrs;  // whose P swing counts
  ClosingLimits table1;
};

ClosingRecord judge_closing(const ClosingMeasurement& m, const ClosingContext& c);

// "breaker 3: angle 1.2/1.1/1.3 deg; slip 0.004 Hz; dV 0.3 %; peak 210 A (1.4x settled);
// P swing 80 kW; cluster 2000 kVA: ok" (or "FLAGGED ieee1547:angle ..."): the event
// detail. No commas, so a plain CSV split keeps it one field.
std::string closing_summary(const ClosingRecord& r);

}  // namespace nmg::sim
