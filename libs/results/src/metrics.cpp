#include "nmg/results/metrics.h"

#include "nmg/results/deviation_metrics.h"
#include "nmg/results/scenario_ids.h"
#include "nmg/results/share_metrics.h"

namespace nmg::results {

namespace {

std::optional<double> v_dev_after_connection(const Table& plant, const std::vector<std::uint16_t>& ibrs,
                                             std::optional<double> all_closed_s, const MetricParams& p) {
  if (!all_closed_s) return std::nullopt;
  const RowRange rows = rows_from(plant, *all_closed_s + p.settle_after_connection_s);
  return max_deviation(plant, ibrs, Quantity::Voltage, p.v_star_v, p.v_star_v, rows);
}

}  // namespace

Metrics compute_metrics(const RunTables& t, const Scenario& s, const MetricParams& p, bool completed) {
  const std::vector<std::uint16_t> ibrs = s.ibr_ids();
  const std::vector<std::uint16_t> breakers = s.breaker_ids();
  const RowRange final_window = final_rows(t.plant, p.final_window_s);
  Metrics m;
  m.sync_time_s = first_agent_flag_times(t, ibrs, "sync");
  m.sync_local_time_s = first_agent_flag_times(t, ibrs, "sync_local");
  m.breaker_close_time_s = breaker_close_times(t.plant, breakers);
  m.all_breakers_closed_time_s = all_breakers_closed_time(t.plant, breakers);
  m.freq_dev_hz_final = max_deviation(t.plant, ibrs, Quantity::Frequency, p.f_star_hz, 1.0, final_window);
  m.p_share_error = share_error(t, ibrs, Quantity::ActivePower, "p_star_w", p.share_min_setpoint, final_window);
  m.p_share_error_rated = rated_share_error(t.plant, s.ibrs, Quantity::ActivePower, final_window);
  m.q_share_error = rated_share_error(t.plant, s.ibrs, Quantity::ReactivePower, final_window);
  m.p_circulating_w = circulating_power(t.plant, ibrs, Quantity::ActivePower, final_window);
  m.q_circulating_var = circulating_power(t.plant, ibrs, Quantity::ReactivePower, final_window);
  m.v_dev_pu_max_after_connection = v_dev_after_connection(t.plant, ibrs, m.all_breakers_closed_time_s, p);
  m.v_dev_pu_max_final = max_deviation(t.plant, ibrs, Quantity::Voltage, p.v_star_v, p.v_star_v, final_window);
  m.verdict = judge_stability(completed, t, m.freq_dev_hz_final, m.v_dev_pu_max_final, p);
  return m;
}

}  // namespace nmg::results
