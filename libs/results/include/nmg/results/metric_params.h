#pragma once
// The parameters of the physical metrics (docs/outputs.md), written into
// summary.json beside the metrics as `metric_parameters`.
#include <cmath>

namespace nmg::results {

struct MetricParams {
  // Nominal frequency f* (Hz).
  double f_star_hz = 60.0;
  // Nominal voltage V*: the peak phase voltage of the 480 V line-to-line feeder.
  double v_star_v = 480.0 * std::sqrt(2.0) / std::sqrt(3.0);
  // "The end of the run": rows with time_s >= t_last - final_window_s.
  double final_window_s = 1.0;
  // Paper Sec. IV: "following transients for approximately 1 second" after
  // the last breaker closes; voltage after connection is judged from then on.
  double settle_after_connection_s = 1.0;
  // `stable` needs freq_dev_hz_final and v_dev_pu_max_final within these.
  double stable_max_freq_dev_hz = 0.1;
  double stable_max_v_dev_pu = 0.10;
  // p_share_error: IBRs whose setpoint |P*| is below this (W) at a tick are
  // left out of that tick's ratio spread (a ratio to ~0 means nothing).
  double share_min_setpoint = 1.0;
};

}  // namespace nmg::results
