#pragma once
// What the control library needs to know about a neighbour sample the link
// model let through: whether any came, whether its sender is still in the
// run, and how old the newest one is in simulated time.
#include "nmg/control/neighbour_data.h"
#include "nmg/core/sim_time.h"
#include "nmg/sim/agent_model.h"

namespace nmg::models {

// `latest` the newest sample the receiver uses, `live` whether its sender is in the run.
template <class T>
control::SampleAge sample_age(const std::optional<HeldSample<T>>& latest, bool live, Tick now,
                              const ControlClock& clock) {
  return control::SampleAge{.received = latest.has_value(),
                            .lost = !live,
                            .age_ns = latest ? clock.time_of(now - latest->send_tick) : 0};
}

template <class T>
control::SampleAge sample_age(const sim::NeighbourView<T>& view, Tick now, const ControlClock& clock) {
  return sample_age(view.latest, view.live, now, clock);
}

}  // namespace nmg::models
