#pragma once
// The plant's record of each breaker closing (closings.csv in the run folder,
// docs/outputs.md): what the breaker saw across it as it closed, what the
// closing did, and whether IEEE 1547 and the paper's Table I allowed it.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "nmg/core/sim_time.h"

namespace nmg::results {

inline constexpr const char* kClosingsFile = "closings.csv";

// One row of closings.csv. NaN: not measured (a pole the breaker lacks, a
// model without currents).
struct ClosingRecord {
  std::uint16_t breaker_id = 0;
  Tick tick = 0;
  double sim_time_s = 0;
  std::uint16_t mg_a = 0, mg_b = 0;
  double cluster_rating_va = 0;
  std::array<double, 3> angle_deg{};  // poles a, b, c: side mg_a minus side mg_b
  double slip_hz = 0;
  std::array<double, 3> dv_pct{};
  double angle_pos_seq_deg = 0, dv_pos_seq_pct = 0;  // positive sequence, side mg_a minus side mg_b
  double peak_current_a = 0, settled_current_a = 0, inrush_ratio = 0, p_swing_max_w = 0, window_s = 0;
  double ieee1547_max_slip_hz = 0, ieee1547_max_dv_pct = 0, ieee1547_max_angle_deg = 0;
  bool ieee1547_ok = true, table1_ok = true;
  std::vector<std::string> flags;  // e.g. "ieee1547:angle", "table1:slip"

  bool flagged() const { return !ieee1547_ok || !table1_ok; }
  // The largest |angle| and |dv| of the measured poles; NaN if none was measured.
  double max_abs_angle_deg() const;
  double max_abs_dv_pct() const;
};

// Parses closings.csv as the plant writes it. An empty file, a header cut
// short or a last line without its newline count as not written (as for the
// time series); a column missing from the header, a repeated column, a wrong
// field count, a field that is not a number (or not a whole id, or a verdict
// other than 0 or 1) is an InputError naming `source` and the line. Columns
// the reader does not know are ignored.
std::vector<ClosingRecord> parse_closings(std::string_view text, const std::string& source);

// summary.json's `closings` (one object per row, NaN as null, flags as an
// array), `closings_total`, `closings_flagged` and `closings_worst`.
nlohmann::json closings_to_json(const std::vector<ClosingRecord>& closings);

}  // namespace nmg::results
