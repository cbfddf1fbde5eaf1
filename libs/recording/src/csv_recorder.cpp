#include "nmg/recording/csv_recorder.h"

#include <stdexcept>

namespace nmg::recording {

CsvRecorder::CsvRecorder(const std::string& path, const sim::Recordable& source, ControlClock clock, int decimation,
                         bool append)
    : file_(std::fopen(path.c_str(), append ? "a" : "w")), source_(source), clock_(clock), decimation_(decimation) {
  if (!file_) throw std::runtime_error("cannot write time series " + path);
  std::fseek(file_, 0, SEEK_END);
  if (std::ftell(file_) == 0) {
    std::string header = "tick,time_s";
    for (const auto& c : source_.record_columns()) header += "," + c;
    std::fputs((header + "\n").c_str(), file_);
  }
  row_.reserve(source_.record_columns().size());
}

CsvRecorder::~CsvRecorder() { std::fclose(file_); }

void CsvRecorder::record(Tick k) {
  if (k % decimation_ != 0) return;
  row_.clear();
  source_.record_values(row_);
  char buf[40];
  std::snprintf(buf, sizeof buf, "%lld,%.6f", static_cast<long long>(k), clock_.seconds_of(k));
  line_ = buf;
  for (double v : row_) {
    std::snprintf(buf, sizeof buf, ",%.17g", v);  // round-trip precision
    line_ += buf;
  }
  line_ += '\n';
  std::fputs(line_.c_str(), file_);
}

void CsvRecorder::flush() { std::fflush(file_); }

}  // namespace nmg::recording
