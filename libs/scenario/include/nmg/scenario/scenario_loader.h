#pragma once
#include <string>

#include "nmg/scenario/scenario.h"

namespace nmg {

// Reads and validates a scenario file. Any problem is an InputError naming
// the file, the field and the problem; nothing is defaulted silently except
// the documented defaults (docs/scenario.md).
Scenario load_scenario(const std::string& path);

}  // namespace nmg
