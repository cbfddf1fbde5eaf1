#include "nmg/models/model_factory.h"

#include "nmg/emt_plant/emt_plant_model.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/paper_agent.h"
#include "nmg/models/paper_relay.h"
#include "nmg/sim/standin.h"

namespace nmg::models {

std::unique_ptr<sim::PlantModel> make_plant_model(const Scenario& s) {
  if (s.plant_model == PlantModelKind::Emt) {
    return std::make_unique<emt_plant::EmtPlantModel>(emt_plant_config(s));
  }
  return std::make_unique<sim::StandinPlant>(s);
}

std::unique_ptr<sim::AgentLogic> make_agent_logic(const Scenario& s, std::uint16_t ibr_id) {
  if (s.agent_model == AgentModelKind::Paper) return std::make_unique<PaperAgent>(s, ibr_id);
  return std::make_unique<sim::StandinAgent>(s, ibr_id);
}

std::unique_ptr<sim::RelayLogic> make_relay_logic(const Scenario& s, std::uint16_t breaker_id) {
  if (s.relay_model == RelayModelKind::Paper) return std::make_unique<PaperRelay>(s, breaker_id);
  return std::make_unique<sim::StandinRelay>();
}

}  // namespace nmg::models
