#pragma once
// Checks the scenario's model sections before anything starts: parses every
// section the models will read and, for the EMT plant, builds its circuit
// once (feeder file, buses, layout), so a bad file, field or bus is an
// InputError with exit code 2 and no process started.
#include "nmg/scenario/scenario.h"

namespace nmg::models {

void check_models(const Scenario& s);

}  // namespace nmg::models
