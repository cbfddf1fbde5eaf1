#pragma once
// Time series of one process: a row per recorded tick, values printed with a
// fixed, round-trip format (%.17g): equal files mean equal doubles.
#include <cstdio>
#include <string>
#include <vector>

#include "nmg/core/sim_time.h"
#include "nmg/sim/recordable.h"

namespace nmg::recording {

class CsvRecorder {
 public:
  // append: a restarted process continues the file of the one it replaces
  // (the header is written only to an empty file).
  CsvRecorder(const std::string& path, const sim::Recordable& source, ControlClock clock, int decimation,
              bool append = false);
  ~CsvRecorder();
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  // Records tick k if it falls on the decimation grid.
  void record(Tick k);
  void flush();

 private:
  std::FILE* file_;
  const sim::Recordable& source_;
  ControlClock clock_;
  int decimation_;
  std::vector<double> row_;
  std::string line_;
};

}  // namespace nmg::recording
