#include "nmg/results/comtrade_writer.h"

#include <algorithm>
#include <cmath>
#include <ctime>

#include "nmg/results/number_text.h"

namespace nmg::results {

namespace {

constexpr const char* kEol = "\r\n";
constexpr std::size_t kMaxNameLength = 64;
constexpr std::int64_t kMaxTimestamp = 9'999'999'999;  // the 10-digit time stamp field

std::string field(const std::string& s) {
  std::string out = s.substr(0, kMaxNameLength);
  std::replace_if(out.begin(), out.end(), [](char c) { return c == ',' || c == '\r' || c == '\n'; }, ' ');
  return out.empty() ? "-" : out;
}

std::int64_t time_multiplier(const ComtradeRecord& rec) {
  const std::int64_t span = rec.time_us.empty() ? 0 : rec.time_us.back() - rec.time_us.front();
  std::int64_t mult = 1;
  while (span / mult > kMaxTimestamp) mult *= 10;
  return mult;
}

struct Range {
  double lo = 0, hi = 0;
};

// The smallest and largest finite value (0, 0 if there is none).
Range finite_range(const std::vector<double>& values) {
  Range r;
  bool any = false;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    r.lo = any ? std::min(r.lo, v) : v;
    r.hi = any ? std::max(r.hi, v) : v;
    any = true;
  }
  return r;
}

void write_analog_lines(std::ostream& out, const ComtradeRecord& rec) {
  for (std::size_t n = 0; n < rec.analog.size(); ++n) {
    const ComtradeAnalog& c = rec.analog[n];
    const AnalogScaling s = analog_scaling(c.values);
    const Range range = finite_range(c.values);  // quantization is monotonic: its ends give min and max
    const long lo = quantized(range.lo, s), hi = quantized(range.hi, s);
    out << n + 1 << "," << field(c.id) << "," << c.phase << "," << field(c.component) << "," << c.unit << ","
        << round_trip_number(s.a) << "," << round_trip_number(s.b) << ",0," << lo << "," << hi << ",1,1,P" << kEol;
  }
}

void write_digital_lines(std::ostream& out, const ComtradeRecord& rec) {
  for (std::size_t n = 0; n < rec.digital.size(); ++n) {
    const ComtradeDigital& d = rec.digital[n];
    out << n + 1 << "," << field(d.id) << "," << d.phase << "," << field(d.component) << "," << d.normal_state
        << kEol;
  }
}

}  // namespace

AnalogScaling analog_scaling(const std::vector<double>& values) {
  const Range r = finite_range(values);
  const double half_range = 0.5 * (r.hi - r.lo);
  const double a = half_range / static_cast<double>(kComtradeAsciiMax);
  return {a > 0 && std::isfinite(a) ? a : 1.0, r.lo + half_range};
}

long quantized(double value, AnalogScaling s) {
  if (!std::isfinite(value)) return kComtradeMissing;
  const double x = std::round((value - s.b) / s.a);
  return static_cast<long>(std::clamp(x, -static_cast<double>(kComtradeAsciiMax),
                                      static_cast<double>(kComtradeAsciiMax)));
}

std::string comtrade_date(std::int64_t time_us) {
  const std::int64_t seconds = time_us >= 0 ? time_us / 1'000'000 : (time_us - 999'999) / 1'000'000;
  const std::time_t t = static_cast<std::time_t>(seconds);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%02d/%02d/%04d,%02d:%02d:%02d.%06lld", tm.tm_mday, tm.tm_mon + 1,
                tm.tm_year + 1900, tm.tm_hour, tm.tm_min, tm.tm_sec,
                static_cast<long long>(time_us - seconds * 1'000'000));
  return buf;
}

void write_comtrade_cfg(std::ostream& out, const ComtradeRecord& rec) {
  const std::size_t n_analog = rec.analog.size(), n_digital = rec.digital.size();
  out << field(rec.station_name) << "," << field(rec.device_id) << ",1999" << kEol;
  out << n_analog + n_digital << "," << n_analog << "A," << n_digital << "D" << kEol;
  write_analog_lines(out, rec);
  write_digital_lines(out, rec);
  out << round_trip_number(rec.line_frequency_hz) << kEol;
  const bool regular = rec.sample_rate_hz > 0;
  out << (regular ? 1 : 0) << kEol;
  out << (regular ? round_trip_number(rec.sample_rate_hz) : std::string("0")) << "," << rec.time_us.size() << kEol;
  const std::int64_t first_us = rec.time_us.empty() ? 0 : rec.time_us.front();
  out << comtrade_date(first_us) << kEol << comtrade_date(rec.trigger_us) << kEol;
  out << "ASCII" << kEol << time_multiplier(rec) << kEol;
}

void write_comtrade_dat(std::ostream& out, const ComtradeRecord& rec) {
  std::vector<AnalogScaling> scaling;
  for (const ComtradeAnalog& c : rec.analog) scaling.push_back(analog_scaling(c.values));
  const std::int64_t mult = time_multiplier(rec);
  for (std::size_t k = 0; k < rec.time_us.size(); ++k) {
    out << k + 1 << "," << (rec.time_us[k] - rec.time_us.front()) / mult;
    for (std::size_t c = 0; c < rec.analog.size(); ++c) out << "," << quantized(rec.analog[c].values[k], scaling[c]);
    for (const ComtradeDigital& d : rec.digital) out << "," << d.values[k];
    out << kEol;
  }
}

}  // namespace nmg::results
