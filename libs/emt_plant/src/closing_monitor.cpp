#include "nmg/emt_plant/closing_monitor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace nmg::emt_plant {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;
// Below 1 % of nominal a side is dead: its angle means nothing, so neither do angle and slip.
constexpr double kDeadSide = 0.01;

// Wrapped to (-180, 180].
double wrapped_deg(double rad) {
  const double deg = std::remainder(rad, kTwoPi) * 180.0 / std::numbers::pi;
  return deg <= -180.0 ? deg + 360.0 : deg;
}

sim::ClosingMeasurement fresh_record(std::uint16_t breaker_id, const std::vector<PowerMeter>& meters) {
  sim::ClosingMeasurement r;
  r.breaker_id = breaker_id;
  for (const PowerMeter& m : meters) r.p_swing_w.emplace_back(m.ibr_id, 0.0);
  return r;
}

void measure_positive_sequence(const std::array<std::complex<double>, 3>& side_a,
                               const std::array<std::complex<double>, 3>& side_b, double nominal_peak_v,
                               sim::ClosingMeasurement& out) {
  const std::complex<double> v1a = positive_sequence(side_a), v1b = positive_sequence(side_b);
  out.voltage_diff_pos_seq_pct = (std::abs(v1a) - std::abs(v1b)) / nominal_peak_v * 100.0;
  if (std::min(std::abs(v1a), std::abs(v1b)) >= kDeadSide * nominal_peak_v)
    out.angle_pos_seq_deg = wrapped_deg(std::arg(v1a * std::conj(v1b)));
}

}  // namespace

std::complex<double> positive_sequence(const std::array<std::complex<double>, 3>& v) {
  const std::complex<double> a = std::polar(1.0, kTwoPi / 3.0);
  return (v[0] + a * v[1] + a * a * v[2]) / 3.0;
}

std::complex<double> negative_sequence(const std::array<std::complex<double>, 3>& v) {
  const std::complex<double> a = std::polar(1.0, kTwoPi / 3.0);
  return (v[0] + a * a * v[1] + a * v[2]) / 3.0;
}

int samples_per_cycle(std::int64_t step_ns, double frequency_hz) {
  const auto n = std::llround(1e9 / (frequency_hz * static_cast<double>(step_ns)));
  return static_cast<int>(std::max<long long>(n, 1));
}

std::complex<double> window_phasor(std::span<const double> samples, double first_phase_rad, double omega_step_rad) {
  std::complex<double> sum = 0.0;
  for (std::size_t k = 0; k < samples.size(); ++k)
    sum += samples[k] * std::polar(1.0, -(first_phase_rad + static_cast<double>(k) * omega_step_rad));
  return 2.0 * sum / static_cast<double>(samples.size());
}

// The image term: (1/N) sum_k exp(-j 2 omega t_k) has modulus |sin(N omega h) / (N sin(omega h))|.
double window_phasor_error_bound(int samples, double omega_step_rad) {
  const double n = samples;
  return std::abs(std::sin(n * omega_step_rad) / (n * std::sin(omega_step_rad)));
}

std::vector<BreakerPoles> breaker_poles(const PlantCircuit& plant, const std::vector<std::string>& breaker_names) {
  const feeder::CircuitDescription& d = plant.circuit.description;
  std::vector<BreakerPoles> out;
  for (std::size_t b = 0; b < plant.breakers.size(); ++b) {
    std::size_t k = 0;
    auto as_switch = [](auto* brk) -> const emt::Switch* { return brk; };
    while (k < d.switches.size() && std::visit(as_switch, plant.circuit.switches[k]) != plant.breakers[b]) ++k;
    if (k == d.switches.size()) throw std::invalid_argument("EMT plant: breaker " + breaker_names[b] + " not in the circuit");
    const feeder::SwitchBranch& s = d.switches[k];
    const feeder::InterMgBreaker& layout = plant.nmg.layout.breaker(breaker_names[b]);
    const auto mg_of = [&](emt::NodeIndex n) {
      const feeder::Microgrid* mg = plant.nmg.layout.microgrid_of_bus(d.nodes()[static_cast<std::size_t>(n)].bus);
      return mg ? mg->name : std::string();
    };
    BreakerPoles p;
    p.breaker_id = static_cast<std::uint16_t>(b + 1);
    const bool a_is_mg_a = mg_of(s.a.front()) == layout.mg_a;
    if (!a_is_mg_a && mg_of(s.b.front()) != layout.mg_a)
      throw std::invalid_argument("EMT plant: breaker " + breaker_names[b] + ": no terminal in " + layout.mg_a);
    p.side_a = a_is_mg_a ? s.a : s.b;
    p.side_b = a_is_mg_a ? s.b : s.a;
    for (emt::NodeIndex n : p.side_a) {
      const feeder::NodeSpec& node = d.nodes()[static_cast<std::size_t>(n)];
      p.phase.push_back(node.phase);
      p.nominal_peak_v.push_back(std::numbers::sqrt2 * node.base_ln_v);
    }
    p.pole_current_a = std::visit([](auto* brk) { return brk->current_a().data(); }, plant.circuit.switches[k]);
    out.push_back(std::move(p));
  }
  return out;
}

ClosingMonitor::ClosingMonitor(std::vector<BreakerPoles> breakers, std::vector<PowerMeter> meters,
                               std::int64_t step_ns, double frequency_hz)
    : breakers_(std::move(breakers)),
      meters_(std::move(meters)),
      step_ns_(step_ns),
      omega_step_rad_(kTwoPi * frequency_hz * static_cast<double>(step_ns) * 1e-9),
      cycle_(samples_per_cycle(step_ns, frequency_hz)),
      window_steps_(std::llround(static_cast<double>(sim::kClosingWindowNs) / static_cast<double>(step_ns))) {
  for (const BreakerPoles& b : breakers_) {
    if (b.phase.empty() || b.side_a.size() != b.phase.size() || b.side_b.size() != b.phase.size() ||
        b.nominal_peak_v.size() != b.phase.size() || !b.pole_current_a)
      throw std::invalid_argument("ClosingMonitor: breaker " + std::to_string(b.breaker_id) + " is incomplete");
    for (int ph : b.phase)
      if (ph < 1 || ph > 3)
        throw std::invalid_argument("ClosingMonitor: breaker " + std::to_string(b.breaker_id) + ": phase " +
                                    std::to_string(ph));
    first_channel_.push_back(channels_.size());
    for (std::size_t p = 0; p < b.phase.size(); ++p) channels_.insert(channels_.end(), {b.side_a[p], b.side_b[p]});
    windows_.push_back({.record = fresh_record(b.breaker_id, meters_), .p_at_close_w = std::vector<double>(meters_.size())});
  }
  ring_.assign(2 * static_cast<std::size_t>(cycle_) * channels_.size(), 0.0);
  scratch_.resize(static_cast<std::size_t>(cycle_));
}

void ClosingMonitor::after_step(const emt::Simulation& sim) {
  double* row = ring_.data() + next_row_ * channels_.size();
  for (std::size_t c = 0; c < channels_.size(); ++c) row[c] = sim.node_voltage_v(channels_[c]);
  if (++next_row_ == 2 * static_cast<std::size_t>(cycle_)) next_row_ = 0;
  ++rows_written_;
  last_step_ = sim.step_index();
  if (running_ > 0) track_windows(last_step_);
}

void ClosingMonitor::track_windows(std::int64_t step) {
  const std::int64_t settled_from = window_steps_ - cycle_ + 1;  // the window's last cycle
  for (std::size_t b = 0; b < windows_.size(); ++b) {
    Window& w = windows_[b];
    if (!w.running) continue;
    const BreakerPoles& poles = breakers_[b];
    double i_a = 0.0;
    for (std::size_t p = 0; p < poles.phase.size(); ++p) i_a = std::max(i_a, std::abs(poles.pole_current_a[p]));
    sim::ClosingMeasurement& r = w.record;
    r.peak_current_a = std::max(r.peak_current_a, i_a);
    const std::int64_t into = step - w.close_step;
    if (into >= settled_from) r.settled_current_a = std::max(r.settled_current_a, i_a);
    for (std::size_t m = 0; m < meters_.size(); ++m)
      r.p_swing_w[m].second = std::max(r.p_swing_w[m].second, std::abs(*meters_[m].p_w - w.p_at_close_w[m]));
    if (into >= window_steps_) finish(w, step);
  }
}

void ClosingMonitor::finish(Window& w, std::int64_t last_step) {
  const std::int64_t ran = last_step - w.close_step;
  sim::ClosingMeasurement& r = w.record;
  r.window_ns = ran * step_ns_;
  if (ran < window_steps_ - cycle_ + 1) r.settled_current_a = sim::ClosingMeasurement::kNotMeasured;
  if (ran == 0) {  // reopened before a step: nothing measured after closing
    r.peak_current_a = sim::ClosingMeasurement::kNotMeasured;
    for (auto& s : r.p_swing_w) s.second = sim::ClosingMeasurement::kNotMeasured;
  }
  w.running = false;
  w.held = true;
  --running_;
}

// cycle_back 0: the cycle ending at the newest row; 1: the one before.
std::complex<double> ClosingMonitor::channel_phasor(std::size_t channel, int cycle_back) const {
  const auto n = static_cast<std::size_t>(cycle_);
  const std::size_t oldest = (1 - static_cast<std::size_t>(cycle_back)) * n;  // chronological index in the ring
  for (std::size_t k = 0; k < n; ++k)
    scratch_[k] = ring_[((next_row_ + oldest + k) % (2 * n)) * channels_.size() + channel];
  const std::int64_t first_step = last_step_ - static_cast<std::int64_t>((cycle_back + 1) * n) + 1;
  return window_phasor(scratch_, std::remainder(omega_step_rad_ * static_cast<double>(first_step), kTwoPi),
                       omega_step_rad_);
}

void ClosingMonitor::measure_before_closing(std::size_t breaker_index, sim::ClosingMeasurement& out) const {
  if (rows_written_ < 2 * static_cast<std::int64_t>(cycle_)) return;  // the run is younger than two cycles
  const BreakerPoles& b = breakers_[breaker_index];
  const std::size_t first = first_channel_[breaker_index];
  std::complex<double> slip_sum = 0.0;
  int live_poles = 0;
  std::array<std::complex<double>, 3> side_a{}, side_b{};  // by pole a, b, c
  for (std::size_t p = 0; p < b.phase.size(); ++p) {
    const std::size_t ca = first + 2 * p, cb = ca + 1;
    const std::complex<double> va = channel_phasor(ca, 0), vb = channel_phasor(cb, 0);
    const auto pole = static_cast<std::size_t>(b.phase[p] - 1);
    side_a[pole] = va;
    side_b[pole] = vb;
    out.voltage_diff_pct[pole] = (std::abs(va) - std::abs(vb)) / b.nominal_peak_v[p] * 100.0;
    if (std::min(std::abs(va), std::abs(vb)) < kDeadSide * b.nominal_peak_v[p]) continue;
    out.angle_diff_deg[pole] = wrapped_deg(std::arg(va * std::conj(vb)));
    // Phase advance over one cycle, side a against side b, as a unit phasor to average.
    const std::complex<double> advance = va * std::conj(channel_phasor(ca, 1)) * std::conj(vb * std::conj(channel_phasor(cb, 1)));
    slip_sum += std::polar(1.0, std::arg(advance));
    ++live_poles;
  }
  if (b.phase.size() == 3) measure_positive_sequence(side_a, side_b, b.nominal_peak_v.front(), out);
  if (live_poles > 0) {
    const double cycle_s = static_cast<double>(cycle_ * step_ns_) * 1e-9;
    out.slip_hz = std::arg(slip_sum) / (kTwoPi * cycle_s);
  }
}

void ClosingMonitor::breaker_changed(std::size_t breaker_index, bool closed, std::int64_t last_step) {
  Window& w = windows_.at(breaker_index);
  if (!closed) {
    if (w.running) finish(w, last_step);  // a reopening inside the window ends it
    return;
  }
  if (w.running) return;  // already closed
  if (w.held) finished_.push_back(w.record);
  const BreakerPoles& b = breakers_[breaker_index];
  w.record = fresh_record(b.breaker_id, meters_);
  w.record.close_time_ns = last_step * step_ns_;
  measure_before_closing(breaker_index, w.record);
  w.record.peak_current_a = 0.0;
  w.record.settled_current_a = 0.0;
  for (std::size_t m = 0; m < meters_.size(); ++m) w.p_at_close_w[m] = *meters_[m].p_w;
  w.close_step = last_step;
  w.running = true;
  w.held = false;
  ++running_;
}

std::vector<sim::ClosingMeasurement> ClosingMonitor::take(bool run_ending) {
  std::vector<sim::ClosingMeasurement> out = std::move(finished_);
  finished_.clear();
  for (Window& w : windows_) {
    if (w.running && run_ending) finish(w, last_step_);
    if (w.held) out.push_back(w.record);
    w.held = false;
  }
  std::stable_sort(out.begin(), out.end(), [](const auto& x, const auto& y) { return x.close_time_ns < y.close_time_ns; });
  return out;
}

}  // namespace nmg::emt_plant
