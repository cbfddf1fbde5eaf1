#include "nmg/recording/closings_file.h"

#include <cmath>
#include <stdexcept>

namespace nmg::recording {

namespace {

std::string field(double v) {
  if (std::isnan(v)) return "nan";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);  // round-trip precision, as the time series
  return buf;
}

}  // namespace

std::string closings_header() {
  return "breaker_id,tick,sim_time_s,mg_a,mg_b,cluster_rating_va,angle_a_deg,angle_b_deg,angle_c_deg,slip_hz,"
         "dv_a_pct,dv_b_pct,dv_c_pct,angle_pos_seq_deg,dv_pos_seq_pct,peak_current_a,settled_current_a,inrush_ratio,p_swing_max_w,window_s,"
         "ieee1547_max_slip_hz,ieee1547_max_dv_pct,ieee1547_max_angle_deg,ieee1547_ok,table1_ok,flags";
}

std::string closings_row(const sim::ClosingRecord& r, ControlClock clock) {
  const sim::ClosingMeasurement& m = r.measured;
  std::string row = std::to_string(m.breaker_id) + "," + std::to_string(r.tick) + "," +
                    field(clock.seconds_of(r.tick)) + "," + std::to_string(r.mg_a) + "," + std::to_string(r.mg_b) +
                    "," + field(r.cluster_rating_va);
  for (double v : m.angle_diff_deg) row += "," + field(v);
  row += "," + field(m.slip_hz);
  for (double v : m.voltage_diff_pct) row += "," + field(v);
  for (double v : {m.angle_pos_seq_deg, m.voltage_diff_pos_seq_pct, m.peak_current_a, m.settled_current_a, r.inrush_ratio, r.p_swing_max_w,
                   static_cast<double>(m.window_ns) * 1e-9, r.ieee1547.max_slip_hz, r.ieee1547.max_voltage_diff_pct,
                   r.ieee1547.max_angle_deg}) {
    row += "," + field(v);
  }
  row += std::string(",") + (r.ieee1547_ok ? "1" : "0") + "," + (r.table1_ok ? "1" : "0") + ",";
  for (std::size_t k = 0; k < r.flags.size(); ++k) row += (k ? ";" : "") + r.flags[k];
  return row;
}

ClosingsFile::ClosingsFile(const std::string& path, ControlClock clock)
    : file_(std::fopen(path.c_str(), "w")), clock_(clock) {
  if (!file_) throw std::runtime_error("cannot write closings file " + path);
  std::fputs((closings_header() + "\n").c_str(), file_);
  std::fflush(file_);
}

ClosingsFile::~ClosingsFile() {
  if (file_) std::fclose(file_);
}

void ClosingsFile::write(const std::vector<sim::ClosingRecord>& records) {
  for (const sim::ClosingRecord& r : records) std::fputs((closings_row(r, clock_) + "\n").c_str(), file_);
  if (!records.empty()) std::fflush(file_);
}

}  // namespace nmg::recording
