#pragma once
// Event-like metrics: the first simulated time a recorded flag is set.
#include <cstdint>
#include <map>
#include <optional>
#include <string_view>
#include <vector>

#include "nmg/results/run_tables.h"

namespace nmg::results {

using TimeById = std::map<std::uint16_t, std::optional<double>>;  // null: never

// Whether a recorded breakers_closed_mask value has the bit of every listed
// breaker set (false for a value that is not a whole number of ids).
bool mask_has_all(double recorded_mask, const std::vector<std::uint16_t>& breaker_ids);

// Per IBR, the time of the first row of agent<i>.csv whose `flag` column is
// 1 (sync or sync_local); null if never, if the file or the column is missing.
TimeById first_agent_flag_times(const RunTables& t, const std::vector<std::uint16_t>& ibr_ids,
                                std::string_view flag);
// Per breaker, the first time its bit (b-1) is set in plant breakers_closed_mask.
TimeById breaker_close_times(const Table& plant, const std::vector<std::uint16_t>& breaker_ids);
// The first time every listed breaker is closed at once; null if never, if
// there are no breakers or the mask is not recorded.
std::optional<double> all_breakers_closed_time(const Table& plant, const std::vector<std::uint16_t>& breaker_ids);

}  // namespace nmg::results
