#pragma once
// Builds the plant model, agent logic and relay logic the scenario names
// (model_registry.h).
// Throws InputError for a bad model section (model_checks.h runs the same
// parsing before anything starts).
#include <cstdint>
#include <memory>

#include "nmg/scenario/scenario.h"
#include "nmg/sim/agent_model.h"
#include "nmg/sim/plant_model.h"
#include "nmg/sim/relay_model.h"

namespace nmg::models {

std::unique_ptr<sim::PlantModel> make_plant_model(const Scenario& s);
std::unique_ptr<sim::AgentModel> make_agent_model(const Scenario& s, std::uint16_t ibr_id);
std::unique_ptr<sim::RelayModel> make_relay_model(const Scenario& s, std::uint16_t breaker_id);

}  // namespace nmg::models
