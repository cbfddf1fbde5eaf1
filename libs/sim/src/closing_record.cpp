#include "nmg/sim/closing_record.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace nmg::sim {

namespace {

// The largest |x| of the measured values; NaN if none is measured.
double max_abs(std::initializer_list<double> values) {
  double out = ClosingMeasurement::kNotMeasured;
  for (double v : values) {
    if (std::isnan(v)) continue;
    out = std::isnan(out) ? std::abs(v) : std::max(out, std::abs(v));
  }
  return out;
}

double max_abs(const std::array<double, 3>& v) { return max_abs({v[0], v[1], v[2]}); }

// Appends "<set>:<what>" for each limit the measured figures reach or pass.
bool within(const ClosingMeasurement& m, const ClosingLimits& lim, const char* set, std::vector<std::string>& flags) {
  const std::size_t before = flags.size();
  const auto check = [&](double value, double limit, const char* what) {
    if (!std::isnan(value) && value >= limit) flags.push_back(std::string(set) + ":" + what);
  };
  check(std::abs(m.slip_hz), lim.max_slip_hz, "slip");
  check(max_abs(m.voltage_diff_pct), lim.max_voltage_diff_pct, "voltage");
  check(max_abs(m.angle_diff_deg), lim.max_angle_deg, "angle");
  return flags.size() == before;
}

std::string number(double v, int decimals) {
  if (std::isnan(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

ClosingLimits ieee1547_sync_limits(double aggregate_rating_va) {
  if (aggregate_rating_va <= 500e3) return {0.3, 10.0, 20.0};
  if (aggregate_rating_va <= 1500e3) return {0.2, 5.0, 15.0};
  return {0.1, 3.0, 10.0};
}

ClosingLimits table1_limits_across_breaker(double max_frequency_error_hz, double max_voltage_error_percent,
                                           double max_phase_sum_deg) {
  return {2.0 * max_frequency_error_hz, 2.0 * max_voltage_error_percent, max_phase_sum_deg};
}

ClosingRecord judge_closing(const ClosingMeasurement& m, const ClosingContext& c) {
  ClosingRecord r;
  r.measured = m;
  r.tick = c.tick;
  r.mg_a = c.mg_a;
  r.mg_b = c.mg_b;
  r.cluster_rating_va = c.cluster_rating_va;
  if (m.settled_current_a > 0.0) r.inrush_ratio = m.peak_current_a / m.settled_current_a;
  for (const auto& [ibr, swing] : m.p_swing_w) {
    if (std::find(c.cluster_ibrs.begin(), c.cluster_ibrs.end(), ibr) == c.cluster_ibrs.end()) continue;
    r.p_swing_max_w = max_abs({r.p_swing_max_w, swing});
  }
  r.ieee1547 = ieee1547_sync_limits(c.cluster_rating_va);
  r.table1 = c.table1;
  r.ieee1547_ok = within(m, r.ieee1547, "ieee1547", r.flags);
  r.table1_ok = within(m, r.table1, "table1", r.flags);
  return r;
}

std::string closing_summary(const ClosingRecord& r) {
  const ClosingMeasurement& m = r.measured;
  std::string out = "breaker " + std::to_string(m.breaker_id) + ": angle " +
                    number(m.angle_diff_deg[0], 2) + "/" + number(m.angle_diff_deg[1], 2) + "/" +
                    number(m.angle_diff_deg[2], 2) + " deg; slip " + number(m.slip_hz, 4) + " Hz; dV " +
                    number(max_abs(m.voltage_diff_pct), 2) + " %; peak " + number(m.peak_current_a, 0) +
                    " A (" + number(r.inrush_ratio, 2) + "x settled); P swing " +
                    number(r.p_swing_max_w * 1e-3, 1) + " kW; cluster " +
                    number(r.cluster_rating_va * 1e-3, 0) + " kVA: ";
  if (!r.flagged()) return out + "ok";
  out += "FLAGGED";
  for (const std::string& f : r.flags) out += " " + f;
  return out;
}

}  // namespace nmg::sim
