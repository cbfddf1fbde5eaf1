#include "nmg/models/model_factory.h"

#include "nmg/models/model_registry.h"

namespace nmg::models {

std::unique_ptr<sim::PlantModel> make_plant_model(const Scenario& s) {
  return chosen_model(plant_models(), s.plant_model).make(s);
}

std::unique_ptr<sim::AgentModel> make_agent_model(const Scenario& s, std::uint16_t ibr_id) {
  return chosen_model(agent_models(), s.agent_model).make(s, ibr_id);
}

std::unique_ptr<sim::RelayModel> make_relay_model(const Scenario& s, std::uint16_t breaker_id) {
  return chosen_model(relay_models(), s.relay_model).make(s, breaker_id);
}

}  // namespace nmg::models
