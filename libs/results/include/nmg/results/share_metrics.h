#pragma once
// Power sharing: how far the IBRs are from carrying their setpoints in the
// same proportion.
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "nmg/results/channels.h"
#include "nmg/results/row_window.h"
#include "nmg/results/run_tables.h"

namespace nmg::results {

// For each plant row in `rows` (tick k): r_i = X_i / X_i* with X_i from the
// plant and X_i* the `setpoint_column` of agent<i>.csv at tick k, over the
// IBRs that have an agent row at k and |X_i*| >= min_setpoint; the row's
// spread is (max r - min r) / |mean r|. Returns the largest spread; null if
// no row had a contributing IBR, or if any IBR's quantity or setpoint column
// is not recorded; NaN if any value involved is NaN.
std::optional<double> share_error(const RunTables& t, const std::vector<std::uint16_t>& ibr_ids, Quantity measured,
                                  std::string_view setpoint_column, double min_setpoint, RowRange rows);

// The spread of one row's ratios (exposed for tests); ratios not empty.
double ratio_spread(const std::vector<double>& ratios);

}  // namespace nmg::results
