#pragma once
// Every model a scenario can name: `plant.model`, `agents.model` and
// `relays.model` pick one by name from these lists (model_registry.cpp). A new
// model is its own file plus one entry here (docs/extending.md); its optional
// section (`agents.<name>`) reaches it unread, in Scenario::agent_model.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nmg/core/input_error.h"
#include "nmg/scenario/scenario.h"
#include "nmg/sim/agent_model.h"
#include "nmg/sim/plant_model.h"
#include "nmg/sim/relay_model.h"

namespace nmg::models {

// The EMT plant's name, for the checks that depend on which plant runs.
inline constexpr const char* kEmtPlantName = "emt";

// `make` builds one instance (for IBR or breaker `id`, where there is one);
// `check` parses the model's section and refuses what the model cannot run,
// before any process starts, with an InputError naming the file and field.
template <class Model, class... Id>
struct ModelEntry {
  std::string name;
  std::string summary;
  std::function<std::unique_ptr<Model>(const Scenario&, Id...)> make;
  std::function<void(const Scenario&)> check = [](const Scenario&) {};
};

using PlantModelEntry = ModelEntry<sim::PlantModel>;
using AgentModelEntry = ModelEntry<sim::AgentModel, std::uint16_t>;
using RelayModelEntry = ModelEntry<sim::RelayModel, std::uint16_t>;

const std::vector<PlantModelEntry>& plant_models();
const std::vector<AgentModelEntry>& agent_models();
const std::vector<RelayModelEntry>& relay_models();

// The entry the scenario chose; an InputError at its `model` field listing
// the known names when there is none of that name.
template <class Entry>
const Entry& chosen_model(const std::vector<Entry>& entries, const ModelChoice& choice) {
  std::string known;
  for (const Entry& e : entries) {
    if (e.name == choice.name) return e;
    known += (known.empty() ? "" : " or ") + e.name;
  }
  choice.name_field.fail("must be " + known + ", not '" + choice.name + "'");
}

}  // namespace nmg::models
