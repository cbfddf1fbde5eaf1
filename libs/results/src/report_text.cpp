#include "nmg/results/report_text.h"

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

}  // namespace

std::string report_text(const Scenario& s, const Metrics& m, const std::string& facts,
                        const std::vector<std::string>& written, const std::vector<std::string>& warnings) {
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
  std::string files;
  for (const std::string& f : written) files += (files.empty() ? "" : ", ") + f;
  out << "  wrote: " << files << "\n";
  for (const std::string& w : warnings) out << "  warning: " << w << "\n";
  return out.str();
}

}  // namespace nmg::results
