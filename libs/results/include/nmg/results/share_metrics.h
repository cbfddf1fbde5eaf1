#pragma once
// Power sharing: how far the IBRs are from carrying their setpoints in the
// same proportion, how far apart they are in per unit of their ratings, and
// how much power they push around among themselves (docs/outputs.md).
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "nmg/results/channels.h"
#include "nmg/results/row_window.h"
#include "nmg/results/run_tables.h"
#include "nmg/scenario/scenario.h"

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

// For each plant row in `rows`: max_i X_i / S_i - min_i X_i / S_i over every
// IBR of `ibrs` (X_i from the plant, S_i its rating_va); the mean over the
// rows. No setpoint divides it, so a setpoint near zero or negative changes
// nothing. Null if there are no rows or an IBR's quantity is not recorded;
// NaN if any value is NaN.
std::optional<double> rated_share_error(const Table& plant, const std::vector<IbrConfig>& ibrs, Quantity measured,
                                        RowRange rows);

// For each plant row in `rows`: (sum_i |X_i| - |sum_i X_i|) / 2, the power
// the IBRs exchange among themselves rather than deliver (what those pushing
// it out give to those taking it in); the mean over the rows, in W or var.
// Null and NaN as rated_share_error.
std::optional<double> circulating_power(const Table& plant, const std::vector<std::uint16_t>& ibr_ids,
                                        Quantity measured, RowRange rows);

// One row's figures (exposed for tests); values not empty.
double per_unit_spread(const std::vector<double>& per_unit);
double circulating(const std::vector<double>& values);

}  // namespace nmg::results
