#pragma once
// COMTRADE IEEE C37.111-1999, ASCII: the .cfg and .dat text of a record.
// Lines end in CR LF; fields are comma-separated, so commas (and line
// breaks) in names become spaces, and names are cut to 64 characters.
//
// ASCII data values are integers. Each analog channel gets its own scaling
// value = a * x + b: b the middle of the channel's finite range, a its half
// range / 99998 (a = 1 for a constant channel), so x spans -99998..99998
// and the quantization step is a (error <= a / 2); 99999 marks a missing
// (non-finite) value. Time stamps are microseconds from the first sample
// (timemult 1, or a power of ten if the run outlasts the 10-digit field).
// The record's dates count simulated time from 01/01/1970 00:00:00: a run
// has no calendar time of its own, and equal runs give equal files.
#include <cstdint>
#include <ostream>
#include <string>

#include "nmg/results/comtrade_record.h"

namespace nmg::results {

inline constexpr long kComtradeAsciiMax = 99998;
inline constexpr long kComtradeMissing = 99999;

struct AnalogScaling {
  double a = 1.0, b = 0.0;
};

AnalogScaling analog_scaling(const std::vector<double>& values);
long quantized(double value, AnalogScaling s);  // kComtradeMissing if not finite
std::string comtrade_date(std::int64_t time_us);  // dd/mm/yyyy,hh:mm:ss.ssssss

void write_comtrade_cfg(std::ostream& out, const ComtradeRecord& rec);
void write_comtrade_dat(std::ostream& out, const ComtradeRecord& rec);

}  // namespace nmg::results
