#include "nmg/models/model_registry.h"

#include "nmg/emt_plant/emt_plant_model.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/model_checks.h"
#include "nmg/models/paper_agent.h"
#include "nmg/models/paper_relay.h"
#include "nmg/sim/standin.h"

namespace nmg::models {

// The first entry of each list is the default (a scenario without `model`).

const std::vector<PlantModelEntry>& plant_models() {
  static const std::vector<PlantModelEntry> entries{
      {"standin", "protocol stand-in dynamics (plant.standin): exercises every topic, not physics",
       [](const Scenario& s) { return std::make_unique<sim::StandinPlant>(s); }, check_standin_plant},
      {"emt", "the EMT plant: the feeder with switching or averaged grid-forming inverters (plant.emt)",
       [](const Scenario& s) { return std::make_unique<emt_plant::EmtPlantModel>(emt_plant_config(s)); },
       check_emt_plant},
  };
  return entries;
}

const std::vector<AgentModelEntry>& agent_models() {
  static const std::vector<AgentModelEntry> entries{
      {"standin", "stand-in frequency consensus (plant.standin's gains): protocol tests",
       [](const Scenario& s, std::uint16_t ibr_id) { return std::make_unique<sim::StandinAgent>(s, ibr_id); }},
      {"paper", "the paper's droop, DAPI, phase consensus and sync check (agents.paper)",
       [](const Scenario& s, std::uint16_t ibr_id) { return std::make_unique<PaperAgent>(s, ibr_id); },
       check_paper_agents},
  };
  return entries;
}

const std::vector<RelayModelEntry>& relay_models() {
  static const std::vector<RelayModelEntry> entries{
      {"standin", "closes on both sides' sync flags: protocol tests",
       [](const Scenario&, std::uint16_t) { return std::make_unique<sim::StandinRelay>(); }},
      {"paper", "the Fig. 4 latch on fresh IBR_SYNC and 50/51 overcurrent protection (relays.paper)",
       [](const Scenario& s, std::uint16_t breaker_id) { return std::make_unique<PaperRelay>(s, breaker_id); },
       check_paper_relays},
  };
  return entries;
}

}  // namespace nmg::models
