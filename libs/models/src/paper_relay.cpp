#include "nmg/models/paper_relay.h"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "nmg/models/paper_params.h"
#include "nmg/models/sample_age.h"

namespace nmg::models {

PaperRelay::PaperRelay(const Scenario& s, std::uint16_t breaker_id)
    : clock_(s.clock()), params_(paper_relay_params(s)), breaker_id_(breaker_id), protection_(paper_relay_protection(s)) {}

namespace {

// The largest pole current of breaker_id in the clock; 0 from a plant without currents.
double largest_pole_a(const sim::ClockData& clock, std::uint16_t breaker_id) {
  const std::size_t first = 3 * (breaker_id - 1u);
  if (clock.breaker_current_rms_a.size() < first + 3) return 0.0;
  const auto* poles = clock.breaker_current_rms_a.data() + first;
  return std::max({poles[0], poles[1], poles[2]});
}

// Side a minus side b, per unit; NaN from a plant without side voltages.
double tie_voltage_difference(const sim::ClockData& clock, std::uint16_t breaker_id) {
  const std::size_t first = 2 * (breaker_id - 1u);
  if (clock.breaker_side_v_pu.size() < first + 2) return std::numeric_limits<double>::quiet_NaN();
  return clock.breaker_side_v_pu[first] - clock.breaker_side_v_pu[first + 1];
}

}  // namespace

bool PaperRelay::step(const sim::RelayTickInput& in) {
  sides_.resize(in.sides.size());
  for (std::size_t j = 0; j < in.sides.size(); ++j) {
    const auto& view = in.sides[j];
    sides_[j] = {view.ibr_id, view.latest && view.latest->value.sync, sample_age(view, in.clock.tick, clock_)};
  }
  // Fig. 4's reset: the plant opened this breaker on its own (a trip) and
  // waits for the relay to answer open before it takes a close again.
  const bool opened_by_plant = mask_has(in.clock.breakers_reset, in.breaker_id);
  current_a_ = largest_pole_a(in.clock, breaker_id_);
  const control::OvercurrentResult oc = control::overcurrent_step(protection_, overcurrent_, current_a_, clock_.period_ns);
  overcurrent_ = oc.next;
  if (!mask_has(in.clock.breakers_closed, breaker_id_)) tripping_ = false;
  else if (oc.trip && !tripping_) {
    tripping_ = true;
    trip_current_a_ = current_a_;
  }
  tie_dv_pu_ = tie_voltage_difference(in.clock, breaker_id_);
  last_ = control::relay_logic_step(params_, latch_,
                                    control::RelayLogicInputs{sides_, opened_by_plant || tripping_, tie_dv_pu_});
  latch_ = last_.latch;
  return last_.close_command;
}

std::string PaperRelay::trip_cause() const {
  if (!tripping_) return {};
  char buf[96];
  std::snprintf(buf, sizeof buf, "overcurrent at %.0f A (pickup %.0f A)", trip_current_a_, protection_.pickup_a);
  return buf;
}

std::vector<std::string> PaperRelay::record_columns() const {
  return {"close", "all_sides_synced", "armed", "current_a", "overcurrent_progress", "tie_dv_pu", "tie_voltage_ok"};
}

void PaperRelay::record_values(std::vector<double>& out) const {
  const auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  out.insert(out.end(), {flag(last_.close_command), flag(last_.all_sides_synced), flag(latch_.armed), current_a_,
                         overcurrent_.inverse_progress, tie_dv_pu_, flag(last_.tie_voltage_ok)});
}

}  // namespace nmg::models
