#include "nmg/control/sync_check_local_fig2.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "nmg/control/angle.h"

namespace nmg::control {

namespace {

struct PhaseSum {
  double sum_rad = 0.0;
  bool complete = true;
};

PhaseSum absolute_phase_sum(double theta_rad, std::span<const NeighbourTerm> neighbours) {
  PhaseSum result;
  for (const NeighbourTerm& term : neighbours) {
    if (term.weight == 0.0 || term.freshness == Freshness::lost) continue;
    if (term.freshness != Freshness::fresh) {
      result.complete = false;
      continue;
    }
    result.sum_rad += term.weight * std::abs(phase_difference(theta_rad, term.value));
  }
  return result;
}

// V against V*, or, with a tie voltage trim, against the stretch from V* to the matched V*:
// V anywhere on it is on target (0 off).
double voltage_off_target_v(const SyncCheckLocalInputs& in) {
  const double low = std::min(in.v_star_v, in.v_star_v + in.v_trim_v);
  const double high = std::max(in.v_star_v, in.v_star_v + in.v_trim_v);
  if (in.v_measured_v < low) return in.v_measured_v - low;
  if (in.v_measured_v > high) return in.v_measured_v - high;
  return 0.0;
}

}  // namespace

SyncCheckLocalResult sync_check_local(const SyncCheckLocalParams& params,
                                      const DwellState& dwell, const SyncCheckLocalInputs& in) {
  SyncCheckLocalResult out;
  out.frequency_error_hz =
      (in.omega_measured_rad_s - in.omega_star_rad_s) / (2.0 * std::numbers::pi);
  out.voltage_error_fraction = voltage_off_target_v(in) / in.v_star_v;
  const PhaseSum phase = absolute_phase_sum(in.theta_rad, in.theta_neighbours);
  out.phase_sum_rad = phase.sum_rad;
  out.phase_data_complete = phase.complete;
  // Table I limits are strict inequalities.
  out.conditions_met = in.soft_start_done &&
                       std::abs(out.frequency_error_hz) < params.max_frequency_error_hz &&
                       std::abs(out.voltage_error_fraction) < params.max_voltage_error_fraction &&
                       phase.complete && phase.sum_rad < params.max_phase_sum_rad;
  out.dwell = dwell_step(dwell, out.conditions_met, in.elapsed_ns);
  out.sync_local = dwell_satisfied(out.dwell, params.dwell_ns);
  return out;
}

}  // namespace nmg::control
