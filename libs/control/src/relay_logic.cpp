#include "nmg/control/relay_logic.h"

#include <cmath>

namespace nmg::control {

namespace {

bool all_sides_fresh_and_synced(const RelayLogicParams& params,
                                std::span<const RelaySideSync> sides) {
  if (sides.empty()) return false;
  for (const RelaySideSync& side : sides) {
    if (classify_sample(side.age, params.sync_max_age_ns) != Freshness::fresh || !side.sync) {
      return false;
    }
  }
  return true;
}

}  // namespace

RelayLogicOutputs relay_logic_step(const RelayLogicParams& params, const BreakerLatchState& latch,
                                   const RelayLogicInputs& in) {
  RelayLogicOutputs out;
  out.all_sides_synced = all_sides_fresh_and_synced(params, in.sides);
  out.tie_voltage_ok = params.max_tie_voltage_difference <= 0.0 || std::isnan(in.tie_voltage_difference) ||
                       std::abs(in.tie_voltage_difference) <= params.max_tie_voltage_difference;
  out.latch = breaker_latch_step(latch, {out.all_sides_synced && out.tie_voltage_ok, in.open_command});
  out.close_command = out.latch.close;
  return out;
}

}  // namespace nmg::control
