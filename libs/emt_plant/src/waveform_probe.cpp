#include "nmg/emt_plant/waveform_probe.hpp"

#include <charconv>

#include "nmg/network/network.hpp"

namespace nmg::emt_plant {

namespace {

std::string channel_name(const std::string& bus, int phase) { return "v_" + bus + "." + std::to_string(phase); }

}  // namespace

std::vector<WaveformChannel> resolve_waveform_channels(const feeder::CircuitDescription& circuit,
                                                       const std::vector<std::string>& nodes) {
  std::vector<WaveformChannel> out;
  const auto add = [&](std::size_t k, const std::string& bus, int phase, emt::NodeIndex node) {
    const std::string name = channel_name(bus, phase);
    for (const WaveformChannel& c : out) {
      if (c.name == name) throw WaveformNodeError(k, "node " + bus + "." + std::to_string(phase) + " is listed twice");
    }
    out.push_back({name, node});
  };
  for (std::size_t k = 0; k < nodes.size(); ++k) {
    const std::string entry = network::to_lower(nodes[k]);
    const auto dot = entry.find('.');
    const std::string bus = entry.substr(0, dot);
    if (dot == std::string::npos) {
      const std::size_t before = out.size();
      for (int phase = 1; phase <= 3; ++phase) {
        if (const auto n = circuit.find_node(bus, phase)) add(k, bus, phase, *n);
      }
      if (out.size() == before) throw WaveformNodeError(k, "no bus '" + bus + "' in the plant's circuit");
      continue;
    }
    int phase = 0;
    const char* first = entry.data() + dot + 1;
    const char* last = entry.data() + entry.size();
    const auto [end, ec] = std::from_chars(first, last, phase);
    if (ec != std::errc{} || end != last || phase < 1 || phase > 3) {
      throw WaveformNodeError(k, "'" + nodes[k] + "': the phase after the dot must be 1, 2 or 3");
    }
    const auto n = circuit.find_node(bus, phase);
    if (!n) throw WaveformNodeError(k, "no node '" + entry + "' in the plant's circuit");
    add(k, bus, phase, *n);
  }
  return out;
}

WaveformProbe::WaveformProbe(std::vector<WaveformChannel> channels, const WaveformRequest& request,
                             std::int64_t step_ns, std::int64_t advance_ns)
    : channels_(std::move(channels)), request_(request), step_ns_(step_ns) {
  rows_.reserve(values_for(advance_ns / step_ns));
}

std::size_t WaveformProbe::values_for(std::int64_t steps) const {
  const std::int64_t rows = steps / request_.every_n_steps + 1;
  return static_cast<std::size_t>(rows) * (1 + channels_.size());
}

void WaveformProbe::begin_advance(std::int64_t steps) {
  rows_.clear();
  rows_.reserve(values_for(steps));
}

void WaveformProbe::sample(const emt::Simulation& sim) {
  const std::int64_t step = sim.step_index();
  const std::int64_t t_ns = step * step_ns_;
  if (step % request_.every_n_steps != 0 || t_ns < request_.from_ns || t_ns > request_.to_ns) return;
  rows_.push_back(static_cast<double>(t_ns) * 1e-9);
  for (const WaveformChannel& c : channels_) rows_.push_back(sim.node_voltage_v(c.node));
}

std::vector<std::string> WaveformProbe::waveform_columns() const {
  std::vector<std::string> out;
  for (const WaveformChannel& c : channels_) out.push_back(c.name);
  return out;
}

}  // namespace nmg::emt_plant
