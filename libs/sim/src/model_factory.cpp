#include "nmg/sim/model_factory.h"

#include <stdexcept>

#include "nmg/sim/standin.h"

namespace nmg::sim {

std::unique_ptr<PlantModel> make_plant_model(const Scenario& s) {
  switch (s.plant_model) {
    case PlantModelKind::Standin: return std::make_unique<StandinPlant>(s);
    case PlantModelKind::Emt: break;
  }
  throw std::runtime_error("plant model 'emt' is not available in this build yet");
}

std::unique_ptr<AgentLogic> make_agent_logic(const Scenario& s, std::uint16_t ibr_id) {
  switch (s.agent_model) {
    case AgentModelKind::Standin: return std::make_unique<StandinAgent>(s, ibr_id);
    case AgentModelKind::Paper: break;
  }
  throw std::runtime_error("agent model 'paper' is not available in this build yet");
}

std::unique_ptr<RelayLogic> make_relay_logic(const Scenario& /*s*/, std::uint16_t /*breaker_id*/) {
  return std::make_unique<StandinRelay>();
}

}  // namespace nmg::sim
