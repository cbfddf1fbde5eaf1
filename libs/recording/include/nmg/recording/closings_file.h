#pragma once
// closings.csv: one row per closing record of the plant (docs/outputs.md),
// written as each record completes, so a run that dies keeps those it had.
#include <cstdio>
#include <string>
#include <vector>

#include "nmg/core/sim_time.h"
#include "nmg/sim/closing_record.h"

namespace nmg::recording {

class ClosingsFile {
 public:
  ClosingsFile(const std::string& path, ControlClock clock);  // writes the header
  ~ClosingsFile();
  ClosingsFile(const ClosingsFile&) = delete;
  ClosingsFile& operator=(const ClosingsFile&) = delete;

  void write(const std::vector<sim::ClosingRecord>& records);

 private:
  std::FILE* file_;
  ControlClock clock_;
};

// The row of one record, without its newline (exposed for tests).
std::string closings_header();
std::string closings_row(const sim::ClosingRecord& r, ControlClock clock);

}  // namespace nmg::recording
