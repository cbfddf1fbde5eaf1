#pragma once
// How the results name the scenario's IBRs and breakers (their ids: Scenario::ibr_ids()).
#include <cstdint>
#include <string>
#include <vector>

#include "nmg/scenario/scenario.h"

namespace nmg::results {

// Their names, else IBR<id> and BRK<id> (the scenario loader's defaults).
std::string ibr_label(const IbrConfig& i);
std::string breaker_label(const BreakerConfig& b);

}  // namespace nmg::results
