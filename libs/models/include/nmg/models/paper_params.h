#pragma once
// The paper's controller and relay parameters for one IBR or relay: the
// sections agents.paper and relays.paper (model_parameters.h) completed with
// the IBR's own values from `ibrs` and the run's clock. Errors are InputError
// naming file and field.
#include <cstdint>

#include "nmg/control/consensus_plausibility.h"
#include "nmg/control/ibr_controller.h"
#include "nmg/control/overcurrent_50_51.h"
#include "nmg/control/relay_logic.h"
#include "nmg/models/model_parameters.h"
#include "nmg/scenario/scenario.h"
#include "nmg/sim/closing_record.h"

namespace nmg::models {

// Parameters of IBR ibr_id's controller; its MG id is the IBR's microgrid.
control::IbrControllerParams paper_controller_params(const Scenario& s, std::uint16_t ibr_id);

SetpointSource paper_setpoint_source(const Scenario& s);

// agents.paper.plausibility_guard.enabled, and the bounds it holds the
// samples of IBR `sender` to.
bool paper_plausibility_guard(const Scenario& s);
control::ConsensusBounds paper_consensus_bounds(const Scenario& s, std::uint16_t sender);

control::RelayLogicParams paper_relay_params(const Scenario& s);

// The relays' overcurrent protection (relays.paper.overcurrent).
control::OvercurrentParams paper_relay_protection(const Scenario& s);

// The scenario's Table I limits (agents.paper.sync_check, or the paper's when
// absent) as limits across a breaker, for the closing records' verdict.
sim::ClosingLimits table1_closing_limits(const Scenario& s);

// Microgrid ids run 1..mg_count() in the control library's tables.
std::size_t mg_count(const Scenario& s);

}  // namespace nmg::models
