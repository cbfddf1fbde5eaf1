#pragma once
// Deviation of one plant quantity from its nominal value over a window.
#include <cstdint>
#include <optional>
#include <vector>

#include "nmg/results/channels.h"
#include "nmg/results/row_window.h"

namespace nmg::results {

// max over the IBRs and the rows of |x - nominal| / base (base 1: in the
// quantity's unit; base = nominal: per unit). Null if the range is empty or
// any IBR's quantity is not recorded; NaN if any value in it is NaN.
std::optional<double> max_deviation(const Table& plant, const std::vector<std::uint16_t>& ibr_ids, Quantity q,
                                    double nominal, double base, RowRange rows);

}  // namespace nmg::results
