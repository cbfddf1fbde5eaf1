#pragma once
// The EMT plant's configuration from the scenario: plant.emt (feeder file,
// bridge model, taps, inverter and transformer choices), the time section
// (EMT step, control period) and the topology (which MG each IBR forms, at
// which bus; which layout breaker each breaker id is). Errors are InputError
// naming file and field.
#include "nmg/emt_plant/emt_plant_config.hpp"
#include "nmg/scenario/scenario.h"

namespace nmg::models {

emt_plant::EmtPlantConfig emt_plant_config(const Scenario& s);

}  // namespace nmg::models
