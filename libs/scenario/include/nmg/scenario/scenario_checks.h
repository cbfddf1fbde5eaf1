#pragma once
#include "nmg/scenario/scenario.h"

namespace nmg {

// Cross-field checks (ids unique and known, graph connected, periods nest);
// throws InputError. Run by load_scenario, public for tests and tools.
void check_scenario(const Scenario& s);

}  // namespace nmg
