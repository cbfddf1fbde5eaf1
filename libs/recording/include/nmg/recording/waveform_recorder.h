#pragma once
// waveforms.csv of a run: every row a plant's WaveformSource sampled, written
// after each advance (outside the EMT loop). Values are printed with 9
// significant digits (0.01 mV at 4 kV; the file is large at EMT steps), time
// with 9 decimals (the EMT step is a whole number of ns).
#include <cstdio>
#include <memory>
#include <string>

#include "nmg/sim/waveform_source.h"

namespace nmg::recording {

class WaveformRecorder {
 public:
  WaveformRecorder(const std::string& path, const sim::WaveformSource& source);
  ~WaveformRecorder();
  WaveformRecorder(const WaveformRecorder&) = delete;
  WaveformRecorder& operator=(const WaveformRecorder&) = delete;

  // Writes the rows of the last advance.
  void record();
  void flush();

 private:
  std::FILE* file_;
  const sim::WaveformSource& source_;
  std::size_t row_width_;
  std::string line_;
};

// The run's waveforms.csv when the plant records waveforms (source not null), else null.
std::unique_ptr<WaveformRecorder> open_waveform_recorder(const std::string& out_dir, const sim::WaveformSource* source);

}  // namespace nmg::recording
