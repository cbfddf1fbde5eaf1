#include "nmg/results/closings.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "nmg/core/input_error.h"
#include "nmg/results/csv_lines.h"

namespace nmg::results {

namespace {

// Where one field of a row goes: a number, a whole number, a 0/1 verdict or the flags.
using Setter = std::function<void(ClosingRecord&, std::string_view field, const std::string& source,
                                  std::size_t line, std::size_t column)>;

struct ClosingColumn {
  const char* name;
  Setter set;
};

Setter number(double ClosingRecord::* member) {
  return [member](ClosingRecord& c, std::string_view f, const std::string& src, std::size_t line, std::size_t col) {
    c.*member = parse_number(f, src, line, col);
  };
}

Setter pole(std::array<double, 3> ClosingRecord::* member, std::size_t p) {
  return [member, p](ClosingRecord& c, std::string_view f, const std::string& src, std::size_t line,
                     std::size_t col) { (c.*member)[p] = parse_number(f, src, line, col); };
}

double whole_number(std::string_view f, const std::string& src, std::size_t line, std::size_t col, double max) {
  const double v = parse_number(f, src, line, col);
  if (!(v >= 0 && v <= max && v == std::floor(v)))
    throw InputError(src, line_name(line),
                     "field " + std::to_string(col + 1) + " '" + std::string(f) + "' is not a whole number from 0 to " +
                         std::to_string(static_cast<long long>(max)));
  return v;
}

Setter id(std::uint16_t ClosingRecord::* member) {
  return [member](ClosingRecord& c, std::string_view f, const std::string& src, std::size_t line, std::size_t col) {
    c.*member = static_cast<std::uint16_t>(whole_number(f, src, line, col, std::numeric_limits<std::uint16_t>::max()));
  };
}

Setter verdict(bool ClosingRecord::* member) {
  return [member](ClosingRecord& c, std::string_view f, const std::string& src, std::size_t line, std::size_t col) {
    if (f != "0" && f != "1")
      throw InputError(src, line_name(line), "field " + std::to_string(col + 1) + " '" + std::string(f) + "' is not 0 or 1");
    c.*member = f == "1";
  };
}

void set_tick(ClosingRecord& c, std::string_view f, const std::string& src, std::size_t line, std::size_t col) {
  constexpr double kMaxExactTick = 9007199254740992.0;  // 2^53: every whole double below it is exact
  c.tick = static_cast<Tick>(whole_number(f, src, line, col, kMaxExactTick));
}

void set_flags(ClosingRecord& c, std::string_view f, const std::string&, std::size_t, std::size_t) {
  c.flags.clear();
  for (std::size_t start = 0; start < f.size();) {
    const std::size_t semi = std::min(f.find(';', start), f.size());
    if (semi > start) c.flags.emplace_back(f.substr(start, semi - start));
    start = semi + 1;
  }
}

// The columns of closings.csv, in the order the plant writes them.
const std::vector<ClosingColumn>& closing_columns() {
  using C = ClosingRecord;
  static const std::vector<ClosingColumn> columns = {
      {"breaker_id", id(&C::breaker_id)},
      {"tick", set_tick},
      {"sim_time_s", number(&C::sim_time_s)},
      {"mg_a", id(&C::mg_a)},
      {"mg_b", id(&C::mg_b)},
      {"cluster_rating_va", number(&C::cluster_rating_va)},
      {"angle_a_deg", pole(&C::angle_deg, 0)},
      {"angle_b_deg", pole(&C::angle_deg, 1)},
      {"angle_c_deg", pole(&C::angle_deg, 2)},
      {"slip_hz", number(&C::slip_hz)},
      {"dv_a_pct", pole(&C::dv_pct, 0)},
      {"dv_b_pct", pole(&C::dv_pct, 1)},
      {"dv_c_pct", pole(&C::dv_pct, 2)},
      {"angle_pos_seq_deg", number(&C::angle_pos_seq_deg)},
      {"dv_pos_seq_pct", number(&C::dv_pos_seq_pct)},
      {"peak_current_a", number(&C::peak_current_a)},
      {"settled_current_a", number(&C::settled_current_a)},
      {"inrush_ratio", number(&C::inrush_ratio)},
      {"p_swing_max_w", number(&C::p_swing_max_w)},
      {"window_s", number(&C::window_s)},
      {"ieee1547_max_slip_hz", number(&C::ieee1547_max_slip_hz)},
      {"ieee1547_max_dv_pct", number(&C::ieee1547_max_dv_pct)},
      {"ieee1547_max_angle_deg", number(&C::ieee1547_max_angle_deg)},
      {"ieee1547_ok", verdict(&C::ieee1547_ok)},
      {"table1_ok", verdict(&C::table1_ok)},
      {"flags", set_flags},
  };
  return columns;
}

// For each known column, its index in the header.
std::vector<std::size_t> header_indices(const std::vector<std::string>& header, const std::string& source) {
  std::vector<std::size_t> out;
  for (const ClosingColumn& c : closing_columns()) {
    std::size_t i = 0;
    while (i < header.size() && header[i] != c.name) ++i;
    if (i == header.size())
      throw InputError(source, line_name(0), std::string("column '") + c.name + "' is missing from the header");
    out.push_back(i);
  }
  return out;
}

// The largest |v| of the measured (not NaN) values; NaN if none.
double max_abs_measured(const std::array<double, 3>& v) {
  double m = std::numeric_limits<double>::quiet_NaN();
  for (double x : v) {
    if (!std::isnan(x) && (std::isnan(m) || std::abs(x) > m)) m = std::abs(x);
  }
  return m;
}

nlohmann::json number_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

nlohmann::json closing_to_json(const ClosingRecord& c) {
  return {{"breaker_id", c.breaker_id},
          {"tick", c.tick},
          {"sim_time_s", number_or_null(c.sim_time_s)},
          {"mg_a", c.mg_a},
          {"mg_b", c.mg_b},
          {"cluster_rating_va", number_or_null(c.cluster_rating_va)},
          {"angle_a_deg", number_or_null(c.angle_deg[0])},
          {"angle_b_deg", number_or_null(c.angle_deg[1])},
          {"angle_c_deg", number_or_null(c.angle_deg[2])},
          {"slip_hz", number_or_null(c.slip_hz)},
          {"dv_a_pct", number_or_null(c.dv_pct[0])},
          {"dv_b_pct", number_or_null(c.dv_pct[1])},
          {"dv_c_pct", number_or_null(c.dv_pct[2])},
          {"angle_pos_seq_deg", number_or_null(c.angle_pos_seq_deg)},
          {"dv_pos_seq_pct", number_or_null(c.dv_pos_seq_pct)},
          {"peak_current_a", number_or_null(c.peak_current_a)},
          {"settled_current_a", number_or_null(c.settled_current_a)},
          {"inrush_ratio", number_or_null(c.inrush_ratio)},
          {"p_swing_max_w", number_or_null(c.p_swing_max_w)},
          {"window_s", number_or_null(c.window_s)},
          {"ieee1547_max_slip_hz", number_or_null(c.ieee1547_max_slip_hz)},
          {"ieee1547_max_dv_pct", number_or_null(c.ieee1547_max_dv_pct)},
          {"ieee1547_max_angle_deg", number_or_null(c.ieee1547_max_angle_deg)},
          {"ieee1547_ok", c.ieee1547_ok},
          {"table1_ok", c.table1_ok},
          {"flags", c.flags}};
}

// The largest of the measured values over the closings; null if none was measured.
class MeasuredMax {
 public:
  void add(double v) {
    if (!std::isnan(v) && (!max_ || v > *max_)) max_ = v;
  }
  nlohmann::json json() const { return max_ ? number_or_null(*max_) : nlohmann::json(nullptr); }

 private:
  std::optional<double> max_;
};

}  // namespace

double ClosingRecord::max_abs_angle_deg() const { return max_abs_measured(angle_deg); }
double ClosingRecord::max_abs_dv_pct() const { return max_abs_measured(dv_pct); }

std::vector<ClosingRecord> parse_closings(std::string_view text, const std::string& source) {
  const std::vector<std::string_view> lines = complete_lines(text);
  std::vector<ClosingRecord> out;
  if (lines.empty()) return out;
  const std::vector<std::string> header = header_names(lines[0], source);
  const std::vector<std::size_t> at = header_indices(header, source);
  const std::vector<ClosingColumn>& columns = closing_columns();
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const std::vector<std::string_view> fields = row_fields(lines[l], header.size(), source, l);
    ClosingRecord c;
    for (std::size_t k = 0; k < columns.size(); ++k) columns[k].set(c, fields[at[k]], source, l, at[k]);
    out.push_back(std::move(c));
  }
  return out;
}

nlohmann::json closings_to_json(const std::vector<ClosingRecord>& closings) {
  nlohmann::json rows = nlohmann::json::array();
  int flagged = 0, failed_ieee1547 = 0, failed_table1 = 0;
  MeasuredMax angle, slip, dv, inrush, p_swing;
  for (const ClosingRecord& c : closings) {
    rows.push_back(closing_to_json(c));
    flagged += c.flagged() ? 1 : 0;
    failed_ieee1547 += c.ieee1547_ok ? 0 : 1;
    failed_table1 += c.table1_ok ? 0 : 1;
    angle.add(c.max_abs_angle_deg());
    slip.add(std::abs(c.slip_hz));
    dv.add(c.max_abs_dv_pct());
    inrush.add(c.inrush_ratio);
    p_swing.add(c.p_swing_max_w);
  }
  return {{"closings", rows},
          {"closings_total", closings.size()},
          {"closings_flagged", flagged},
          {"closings_failed_ieee1547", failed_ieee1547},
          {"closings_failed_table1", failed_table1},
          {"closings_worst",
           {{"max_abs_angle_deg", angle.json()},
            {"max_abs_slip_hz", slip.json()},
            {"max_abs_dv_pct", dv.json()},
            {"max_inrush_ratio", inrush.json()},
            {"max_p_swing_w", p_swing.json()}}}};
}

}  // namespace nmg::results
