#include "nmg/recording/waveform_recorder.h"

#include <stdexcept>

#include "nmg/recording/output_files.h"

namespace nmg::recording {

WaveformRecorder::WaveformRecorder(const std::string& path, const sim::WaveformSource& source)
    : file_(std::fopen(path.c_str(), "w")), source_(source), row_width_(1 + source.waveform_columns().size()) {
  if (!file_) throw std::runtime_error("cannot write waveforms " + path);
  std::string header = "time_s";
  for (const auto& c : source_.waveform_columns()) header += "," + c;
  std::fputs((header + "\n").c_str(), file_);
}

WaveformRecorder::~WaveformRecorder() { std::fclose(file_); }

void WaveformRecorder::record() {
  const std::span<const double> rows = source_.waveform_rows();
  char buf[32];
  for (std::size_t at = 0; at + row_width_ <= rows.size(); at += row_width_) {
    std::snprintf(buf, sizeof buf, "%.9f", rows[at]);
    line_ = buf;
    for (std::size_t c = 1; c < row_width_; ++c) {
      std::snprintf(buf, sizeof buf, ",%.9g", rows[at + c]);
      line_ += buf;
    }
    line_ += '\n';
    std::fputs(line_.c_str(), file_);
  }
}

void WaveformRecorder::flush() { std::fflush(file_); }

std::unique_ptr<WaveformRecorder> open_waveform_recorder(const std::string& out_dir, const sim::WaveformSource* source) {
  return source ? std::make_unique<WaveformRecorder>(waveforms_path(out_dir), *source) : nullptr;
}

}  // namespace nmg::recording
