#pragma once
// Builds the plant model, agent logic and relay logic the scenario names.
#include <memory>

#include "nmg/sim/agent_logic.h"
#include "nmg/sim/plant_model.h"
#include "nmg/sim/relay_logic.h"
#include "nmg/scenario/scenario.h"

namespace nmg::sim {

std::unique_ptr<PlantModel> make_plant_model(const Scenario& s);
std::unique_ptr<AgentLogic> make_agent_logic(const Scenario& s, std::uint16_t ibr_id);
std::unique_ptr<RelayLogic> make_relay_logic(const Scenario& s, std::uint16_t breaker_id);

}  // namespace nmg::sim
