#pragma once
// The electrical figures of every breaker closing (sim::ClosingMeasurement), measured in the
// EMT plant (docs/emt_plant.md, "Closing measurements").
//
//   ClosingMonitor m(breaker_poles(plant_circuit, names), meters, step_ns, 60.0);
//   each EMT step:  sim.step(); m.after_step(sim);           // a few writes, no allocation
//   set_breaker:    m.breaker_changed(index, closed, sim.step_index());  // before the switch
//   m.take(run_ending);                                        // the finished records
//
// Before closing: a ring of the last two cycles (N = round(1 / (f h)) samples each) of every
// pole's voltage on both sides; at the closing, a one-cycle DFT of each side over the cycle
// ending at the closing instant and the cycle before it. After closing: the pole currents and
// every IBR's filtered P over kClosingWindowNs.

#include <array>
#include <complex>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/emt_plant/plant_circuit.hpp"
#include "nmg/sim/closing_measurement.h"

namespace nmg::emt_plant {

// Samples in one fundamental cycle at this step: round(1 / (f h)), at least 1 (833 at 20 us,
// 3333 at 5 us: the window is then 0.04 % and 0.01 % short of a cycle).
int samples_per_cycle(std::int64_t step_ns, double frequency_hz);

// The fundamental phasor of a window of samples x_k = x(t_0 + k h) by a DFT at the nominal
// angular frequency omega: X = (2/N) sum_k x_k exp(-j (first_phase + k omega h)), with
// first_phase = omega t_0, so that x(t) = Re(X exp(j omega t)) (emt/phasor.hpp's convention).
// Exact when N h is a whole number of cycles. With N = round(T/h) it is not: for
// x = A cos(omega t + phi) the error is the image term, of modulus at most
// A |sin(N omega h)| / (N |sin(omega h)|) (about A |1 - N h / T|); window_phasor_error_bound.
std::complex<double> window_phasor(std::span<const double> samples, double first_phase_rad, double omega_step_rad);
double window_phasor_error_bound(int samples, double omega_step_rad);

// V1 = (Va + a Vb + a^2 Vc) / 3, a = exp(j 2 pi / 3): the positive-sequence phasor.
std::complex<double> positive_sequence(const std::array<std::complex<double>, 3>& v);
// V2 = (Va + a^2 Vb + a Vc) / 3: the negative-sequence phasor.
std::complex<double> negative_sequence(const std::array<std::complex<double>, 3>& v);

// One breaker as the monitor sees it: its poles and their nodes on the side of mg_a and mg_b.
struct BreakerPoles {
  std::uint16_t breaker_id = 0;
  std::vector<int> phase;  // per pole: 1, 2 or 3 (a, b, c)
  std::vector<emt::NodeIndex> side_a, side_b;
  std::vector<double> nominal_peak_v;      // per pole: sqrt(2) x the node's base line-to-neutral rms
  const double* pole_current_a = nullptr;  // the breaker's current_a(): one value per pole
};

// Per breaker id - 1, breaker_names = EmtPlantConfig::breaker_ids: the poles from the circuit's
// description, the sides from the layout (the microgrid of each terminal's bus).
// std::invalid_argument if neither terminal lies in mg_a.
std::vector<BreakerPoles> breaker_poles(const PlantCircuit& plant, const std::vector<std::string>& breaker_names);

// An IBR's filtered P: points at its meter's value (GridFormingInverter::measurements().p_w),
// valid for the inverter's life.
struct PowerMeter {
  std::uint16_t ibr_id = 0;
  const double* p_w = nullptr;
};

class ClosingMonitor {
 public:
  // Preallocates every buffer: after_step never allocates.
  ClosingMonitor(std::vector<BreakerPoles> breakers, std::vector<PowerMeter> meters, std::int64_t step_ns,
                 double frequency_hz);

  // After every EMT step: one row of pole voltages into the ring, and the windows running.
  void after_step(const emt::Simulation& sim);
  // Before the switch changes; last_step = the step index of the last solution. Closing an open
  // breaker takes its figures before closing and starts its window; opening ends the window.
  void breaker_changed(std::size_t breaker_index, bool closed, std::int64_t last_step);
  // The records whose window has run (or was ended by a reopening) since the last call, in
  // closing order; with run_ending also those still running, cut at the last step.
  std::vector<sim::ClosingMeasurement> take(bool run_ending);

  int cycle_samples() const { return cycle_; }
  std::int64_t window_steps() const { return window_steps_; }

 private:
  struct Window {
    bool running = false;  // inside its window
    bool held = false;     // a finished record not yet taken
    std::int64_t close_step = 0;
    sim::ClosingMeasurement record;
    std::vector<double> p_at_close_w;  // per meter
  };
  void measure_before_closing(std::size_t breaker_index, sim::ClosingMeasurement& out) const;
  std::complex<double> channel_phasor(std::size_t channel, int cycle_back) const;
  void track_windows(std::int64_t step);
  void finish(Window& w, std::int64_t last_step);

  std::vector<BreakerPoles> breakers_;
  std::vector<PowerMeter> meters_;
  std::int64_t step_ns_;
  double omega_step_rad_;
  int cycle_;                  // N samples per cycle
  std::int64_t window_steps_;  // kClosingWindowNs / h, rounded
  std::vector<emt::NodeIndex> channels_;   // per breaker, per pole: side a, side b
  std::vector<std::size_t> first_channel_;  // per breaker
  std::vector<double> ring_;               // 2N rows of channels_.size() voltages
  std::size_t next_row_ = 0;               // the oldest row, overwritten next
  std::int64_t rows_written_ = 0;
  std::int64_t last_step_ = 0;             // step index of the newest row
  mutable std::vector<double> scratch_;    // one channel's cycle, for the DFT
  std::vector<Window> windows_;            // per breaker
  int running_ = 0;
  std::vector<sim::ClosingMeasurement> finished_;  // moved out of a window reused before take()
};

}  // namespace nmg::emt_plant
