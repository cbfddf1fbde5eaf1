#include "nmg/results/report_text.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "nmg/results/number_text.h"
#include "nmg/results/scenario_ids.h"

namespace nmg::results {

namespace {

std::string value_or_na(std::optional<double> v, const char* unit) {
  return v ? short_number(*v) + (*unit ? std::string(" ") + unit : std::string()) : std::string("n/a");
}

template <typename Item, typename Label>
void times_line(std::ostream& out, const char* title, const std::vector<Item>& items, const TimeById& times,
                Label label) {
  out << "  " << title << ":";
  for (const Item& item : items) {
    const auto it = times.find(item.id);
    out << "  " << label(item) << " "
        << (it != times.end() && it->second ? short_number(*it->second) : std::string("never"));
  }
  out << "\n";
}

std::string verdict_text(const Verdict& v) {
  std::string text = !v.stable ? "cannot be judged" : (*v.stable ? "yes" : "NO");
  for (const std::string& r : v.reasons) text += "; " + r;
  return text;
}

std::string breaker_name(const Scenario& s, std::uint16_t id) {
  for (const BreakerConfig& b : s.breakers) {
    if (b.id == id) return breaker_label(b);
  }
  return "BRK" + std::to_string(id);
}

std::string measured(double v) { return std::isnan(v) ? std::string("n/a") : short_number(v); }

std::string closing_verdict(const ClosingRecord& c) {
  if (!c.flagged()) return "ok";
  std::vector<std::string> why = c.flags;
  if (why.empty()) {
    if (!c.ieee1547_ok) why.push_back("ieee1547");
    if (!c.table1_ok) why.push_back("table1");
  }
  std::string text = "FLAGGED";
  for (std::size_t f = 0; f < why.size(); ++f) text += (f == 0 ? " " : ", ") + why[f];
  return text;
}

}  // namespace

std::string closings_text(const Scenario& s, const std::vector<ClosingRecord>& closings) {
  if (closings.empty()) return "  closings: none recorded\n";
  std::ostringstream out;
  const auto row = [&out](const std::string& breaker, const std::string& time, const std::string& angle,
                          const std::string& slip, const std::string& dv, const std::string& peak,
                          const std::string& inrush, const std::string& verdict) {
    char line[160];
    std::snprintf(line, sizeof line, "  %-12s %10s %11s %10s %8s %10s %7s  ", breaker.c_str(), time.c_str(),
                  angle.c_str(), slip.c_str(), dv.c_str(), peak.c_str(), inrush.c_str());
    out << line << verdict << "\n";
  };
  row("breaker", "time (s)", "angle (deg)", "slip (Hz)", "dv (%)", "peak (A)", "inrush", "verdict");
  for (const ClosingRecord& c : closings) {
    row(breaker_name(s, c.breaker_id), measured(c.sim_time_s), measured(c.max_abs_angle_deg()), measured(c.slip_hz),
        measured(c.max_abs_dv_pct()), measured(c.peak_current_a), measured(c.inrush_ratio), closing_verdict(c));
  }
  return out.str();
}

std::string report_text(const Scenario& s, const Metrics& m, const std::vector<ClosingRecord>& closings,
                        const std::string& facts, const std::vector<std::string>& written,
                        const std::vector<std::string>& warnings) {
  std::ostringstream out;
  out << s.name << ": " << facts << "\n";
  out << "  stable: " << verdict_text(m.verdict) << "\n";
  times_line(out, "sync (s)", s.ibrs, m.sync_time_s, ibr_label);
  times_line(out, "sync_local (s)", s.ibrs, m.sync_local_time_s, ibr_label);
  times_line(out, "breaker closed (s)", s.breakers, m.breaker_close_time_s, breaker_label);
  out << "  all breakers closed: " << value_or_na(m.all_breakers_closed_time_s, "s") << "\n";
  out << "  final window: freq_dev " << value_or_na(m.freq_dev_hz_final, "Hz") << ", v_dev "
      << value_or_na(m.v_dev_pu_max_final, "pu") << ", p_share_error " << value_or_na(m.p_share_error, "")
      << ", q_share_error " << value_or_na(m.q_share_error, "pu") << "\n";
  out << "  final window: p_share_error_rated " << value_or_na(m.p_share_error_rated, "pu") << ", circulating "
      << value_or_na(m.p_circulating_w, "W") << ", " << value_or_na(m.q_circulating_var, "var") << "\n";
  out << "  v_dev after connection: " << value_or_na(m.v_dev_pu_max_after_connection, "pu") << "\n";
  out << closings_text(s, closings);
  std::string files;
  for (const std::string& f : written) files += (files.empty() ? "" : ", ") + f;
  out << "  wrote: " << files << "\n";
  for (const std::string& w : warnings) out << "  warning: " << w << "\n";
  return out.str();
}

}  // namespace nmg::results
