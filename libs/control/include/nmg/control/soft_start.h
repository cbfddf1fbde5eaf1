#pragma once
// Soft start (paper Section IV, UNIFI black-start requirement 2): V* ramps
// linearly from 0 to nominal over the ramp time; while it ramps the MG runs
// decentralized (a = b = 0) and the sync check cannot pass.
#include "nmg/control/paper_parameters.h"

namespace nmg::control {

struct SoftStartParams {
  double v_nominal_v = paper::kVStarPeakV;         // V*, peak phase (Table II)
  Nanoseconds ramp_ns = paper::kSoftStartRampNs;   // 0.5 s (Section IV); 0 = start at nominal
};

struct SoftStartOutputs {
  double v_star_v = 0.0;
  bool ramping = false;  // true until t >= ramp time
};

// t_ns: time since the controller started (the run's t = 0).
SoftStartOutputs soft_start(const SoftStartParams& params, Nanoseconds t_ns);

}  // namespace nmg::control
