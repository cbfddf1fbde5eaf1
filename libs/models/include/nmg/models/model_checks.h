#pragma once
// Checks the scenario's model sections before anything starts: parses every
// section the models will read and, for the EMT plant, builds its circuit
// once (feeder file, buses, layout), so a bad file, field or bus is an
// InputError with exit code 2 and no process started.
#include "nmg/scenario/scenario.h"

namespace nmg::models {

// The registered models' checks for the models the scenario names
// (model_registry.h), and a refusal of any section no model owns.
void check_models(const Scenario& s);

// Each registered model's own check (model_registry.cpp).
void check_standin_plant(const Scenario& s);
void check_emt_plant(const Scenario& s);
void check_paper_agents(const Scenario& s);
void check_paper_relays(const Scenario& s);

}  // namespace nmg::models
