#pragma once
// The scenario's IBRs and breakers as the results name them.
#include <cstdint>
#include <string>
#include <vector>

#include "nmg/scenario/scenario.h"

namespace nmg::results {

std::vector<std::uint16_t> ibr_ids(const Scenario& s);
std::vector<std::uint16_t> breaker_ids(const Scenario& s);
// Their names, else IBR<id> and BRK<id> (the scenario loader's defaults).
std::string ibr_label(const IbrConfig& i);
std::string breaker_label(const BreakerConfig& b);

}  // namespace nmg::results
