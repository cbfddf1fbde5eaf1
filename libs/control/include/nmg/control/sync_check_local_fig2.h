#pragma once
// Local synchronization check of one IBR, paper Fig. 2 and Table I
// ("Proposed work"): an AND of
//   |f_i - f*|            < 0.01 Hz
//   |V_i - V*| / V*       < 1 %
//   sum_j d_ij |theta_i - theta_j| < 2.5 deg   (the phase term of eq. (8))
// held for the dwell time. f_i, V_i, theta_i are the measured PCC values.
// Frequency and voltage are checked against the setpoints f*, V*: these are
// the paper's Delta omega_i = omega_i - omega*, Delta V_i = V_i - V* (eqs.
// 6-7), every IBR regulates to the same f*, V*, so two passing neighbours
// differ by at most twice the tolerance (0.02 Hz, 2 %), far inside IEEE 1547.
// Phase: a d-active neighbour (communication link, electrically apart) whose
// sample is stale or missing makes the check fail; a lost neighbour is dropped
// from the sum (its breaker stays open anyway: its relay sees no fresh flag).
// The check also fails while the soft start ramps.
#include <span>

#include "nmg/control/dwell_timer.h"
#include "nmg/control/neighbour_data.h"
#include "nmg/control/paper_parameters.h"

namespace nmg::control {

struct SyncCheckLocalParams {
  double max_frequency_error_hz = paper::kSyncMaxFrequencyErrorHz;         // Table I
  double max_voltage_error_fraction = paper::kSyncMaxVoltageErrorFraction; // Table I, of V*
  double max_phase_sum_rad = degrees_to_radians(paper::kSyncMaxPhaseSumDeg);  // Table I
  Nanoseconds dwell_ns = brief::kSyncDwellNs;  // brief; 0 = no dwell
};

struct SyncCheckLocalInputs {
  double omega_measured_rad_s = 0.0;
  double omega_star_rad_s = paper::kOmegaStarRadS;
  double v_measured_v = 0.0;           // PCC, peak phase
  double v_star_v = paper::kVStarPeakV;  // nominal V*, not the ramp value
  // The tie voltage trim (tie_voltage_matching.h), V: V from V* to V* + v_trim_v is on
  // target. An IBR inside a cluster cannot move its PCC to its own matched V* (the
  // cluster's other IBRs hold it), so the band is stretched rather than moved; what
  // the tie itself must meet is the relay's voltage check.
  double v_trim_v = 0.0;
  double theta_rad = 0.0;              // own PCC angle
  std::span<const NeighbourTerm> theta_neighbours;  // theta_j, weight d_ij
  bool soft_start_done = false;
  Nanoseconds elapsed_ns = 0;  // since the previous evaluation
};

struct SyncCheckLocalResult {
  DwellState dwell;             // the next state
  double frequency_error_hz = 0.0;
  double voltage_error_fraction = 0.0;
  double phase_sum_rad = 0.0;   // sum_j d_ij |theta_i - theta_j| over fresh neighbours
  bool phase_data_complete = false;  // no d-active neighbour stale or missing
  bool conditions_met = false;  // the AND of Fig. 2 at this instant
  bool sync_local = false;      // conditions held for the dwell: IBR_SYNC,LOCAL,i
};

SyncCheckLocalResult sync_check_local(const SyncCheckLocalParams& params,
                                      const DwellState& dwell, const SyncCheckLocalInputs& in);

}  // namespace nmg::control
