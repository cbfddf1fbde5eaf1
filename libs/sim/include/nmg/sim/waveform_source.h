#pragma once
// Raw waveforms a plant model samples inside its control period (EMT node
// voltages at the EMT step), handed out after each advance.
#include <span>
#include <string>
#include <vector>

namespace nmg::sim {

class WaveformSource {
 public:
  virtual ~WaveformSource() = default;
  // The sampled channels, in row order after the time column.
  virtual std::vector<std::string> waveform_columns() const = 0;
  // The rows sampled during the last advance, row-major: time in seconds, then
  // one value per channel. Valid until the next advance.
  virtual std::span<const double> waveform_rows() const = 0;
};

}  // namespace nmg::sim
