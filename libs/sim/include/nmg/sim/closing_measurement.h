#pragma once
// What a plant model measures across a breaker as it closes: the electrical
// part of a closing record (docs/outputs.md, closings.csv). The plant core
// adds the cluster, its rating and the verdicts (closing_verdict.h).
//
// Timing: the figures before closing (angle, slip, voltage difference) come
// from the voltages of the last cycles before the closing instant; the
// current and power figures from a window after it (kClosingWindowNs). A
// measurement is handed out once its window has run, or cut short when the
// run ends (window_ns then says how long it ran).
#include <array>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "nmg/core/sim_time.h"

namespace nmg::sim {

// The 100 ms: six cycles at 60 Hz, long enough for the inrush peak
// and the first power swing after a closing, short against the ~1 s settling.
inline constexpr SimTimeNs kClosingWindowNs = 100 * kNsPerMilli;

struct ClosingMeasurement {
  static constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

  std::uint16_t breaker_id = 0;
  SimTimeNs close_time_ns = 0;  // the instant the poles closed
  // Per pole a, b, c: side mg_a minus side mg_b, fundamental phasors over the
  // cycle before closing. NaN for a pole the breaker does not have, or a model
  // that cannot measure it.
  std::array<double, 3> angle_diff_deg{kNotMeasured, kNotMeasured, kNotMeasured};  // wrapped to (-180, 180]
  std::array<double, 3> voltage_diff_pct{kNotMeasured, kNotMeasured, kNotMeasured};  // (|V_a|-|V_b|)/V_nom*100
  // The positive-sequence phasors of the two sides (V1 = (Va + a Vb + a^2 Vc)/3),
  // what a sync-check relay set to positive sequence compares; NaN unless the
  // breaker has all three poles.
  double angle_pos_seq_deg = kNotMeasured;
  double voltage_diff_pos_seq_pct = kNotMeasured;  // (|V1_a|-|V1_b|)/V_nom*100
  double slip_hz = kNotMeasured;            // f(side mg_a) - f(side mg_b) just before closing
  double peak_current_a = kNotMeasured;     // max |i| of any pole over the window
  double settled_current_a = kNotMeasured;  // max |i| of any pole over the window's last cycle
  // Per IBR id: max |P(t) - P(t_close)| over the window (filtered P of its meter).
  std::vector<std::pair<std::uint16_t, double>> p_swing_w;
  SimTimeNs window_ns = 0;  // how long the window after closing ran
};

}  // namespace nmg::sim
