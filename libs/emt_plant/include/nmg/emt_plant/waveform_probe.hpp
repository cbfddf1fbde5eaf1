#pragma once
// Raw node voltages of the EMT plant on request (scenario plant.emt.waveforms): chosen
// feeder nodes sampled at every n-th EMT step inside a time window, handed out after each
// advance as sim::WaveformSource rows. Sampling does not allocate within one control period.
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/feeder/circuit_description.hpp"
#include "nmg/sim/waveform_source.h"

namespace nmg::emt_plant {

struct WaveformRequest {
  // "bus" (every phase node of the bus) or "bus.phase", OpenDSS style, feeder buses.
  std::vector<std::string> nodes;
  int every_n_steps = 1;  // 1: every EMT step
  std::int64_t from_ns = 0;
  std::int64_t to_ns = std::numeric_limits<std::int64_t>::max();
  bool enabled() const { return !nodes.empty(); }
};

struct WaveformChannel {
  std::string name;  // "v_<bus>.<phase>"
  emt::NodeIndex node = 0;
};

// A request entry that names no node of the circuit; `index` is its place in the list.
class WaveformNodeError : public std::invalid_argument {
 public:
  WaveformNodeError(std::size_t entry, const std::string& what) : std::invalid_argument(what), index(entry) {}
  std::size_t index;
};

// The channels of the request's nodes; throws WaveformNodeError for an unknown bus or phase.
std::vector<WaveformChannel> resolve_waveform_channels(const feeder::CircuitDescription& circuit,
                                                       const std::vector<std::string>& nodes);

class WaveformProbe final : public sim::WaveformSource {
 public:
  // Reserves the rows of one advance of advance_ns (the control period).
  WaveformProbe(std::vector<WaveformChannel> channels, const WaveformRequest& request, std::int64_t step_ns,
                std::int64_t advance_ns);

  // Forgets the last advance's rows and makes room for `steps` more: a no-op on the
  // reserved capacity for an advance no longer than the one reserved for.
  void begin_advance(std::int64_t steps);
  // After an EMT step: samples the node voltages if the step is on the grid and in the window.
  void sample(const emt::Simulation& sim);

  std::vector<std::string> waveform_columns() const override;
  std::span<const double> waveform_rows() const override { return rows_; }

 private:
  std::size_t values_for(std::int64_t steps) const;

  std::vector<WaveformChannel> channels_;
  WaveformRequest request_;
  std::int64_t step_ns_;
  std::vector<double> rows_;
};

}  // namespace nmg::emt_plant
