#include "nmg/control/soft_start.h"

namespace nmg::control {

SoftStartOutputs soft_start(const SoftStartParams& params, Nanoseconds t_ns) {
  if (t_ns >= params.ramp_ns) return {params.v_nominal_v, false};
  const Nanoseconds elapsed = t_ns > 0 ? t_ns : 0;
  const double fraction = static_cast<double>(elapsed) / static_cast<double>(params.ramp_ns);
  return {params.v_nominal_v * fraction, true};
}

}  // namespace nmg::control
