#pragma once
// What the control library needs to know about a neighbour sample the link
// model let through: whether any came, whether its sender is still in the
// run, and how old the newest one is in simulated time.
#include "nmg/control/neighbour_data.h"
#include "nmg/core/sim_time.h"
#include "nmg/sim/agent_model.h"

namespace nmg::models {

template <class T>
control::SampleAge sample_age(const sim::NeighbourView<T>& view, Tick now, const ControlClock& clock) {
  return control::SampleAge{.received = view.latest.has_value(),
                            .lost = !view.live,
                            .age_ns = view.latest ? clock.time_of(now - view.latest->send_tick) : 0};
}

}  // namespace nmg::models
