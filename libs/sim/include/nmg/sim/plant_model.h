#pragma once
// The physics behind the plant process, advanced one control period at a
// time with the commands held over the period.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "nmg/scenario/scenario.h"
#include "nmg/sim/closing_measurement.h"
#include "nmg/sim/recordable.h"
#include "nmg/sim/sample_data.h"
#include "nmg/sim/short_measurement.h"
#include "nmg/sim/waveform_source.h"

namespace nmg::sim {

class PlantModel : public Recordable {
 public:
  virtual void set_breaker(std::uint16_t breaker_id, bool closed) = 0;
  virtual void apply_command(const CommandData& command) = 0;
  // Advances from t_from to t_to (one control period).
  virtual void advance(SimTimeNs t_from, SimTimeNs t_to) = 0;
  virtual MeasurementData measure(std::uint16_t ibr_id) const = 0;
  // Raw waveforms of the last advance, when the model records any.
  virtual const WaveformSource* waveforms() const { return nullptr; }
  // The closings whose window after closing has run since the last call
  // (closing_measurement.h); with run_ending, also those still open, cut short.
  // A model that measures nothing returns none, and the core records the
  // closing without electrical figures.
  // Whether take_closing_measurements ever hands out anything: if not, the
  // core records each closing at once, without electrical figures.
  virtual bool measures_closings() const { return false; }
  virtual std::vector<ClosingMeasurement> take_closing_measurements(bool run_ending) {
    (void)run_ending;
    return {};
  }
  // Each breaker's pole currents (ClockData::breaker_current_rms_a); a model
  // without currents leaves out empty.
  virtual void breaker_current_rms_a(std::vector<double>& out) const { out.clear(); }
  // Each breaker's side voltages (ClockData::breaker_side_v_pu); a model without
  // them leaves out empty.
  virtual void breaker_side_v_pu(std::vector<double>& out) const { out.clear(); }
  // And their unbalance (ClockData::breaker_side_unbalance); empty from a model without it.
  virtual void breaker_side_unbalance(std::vector<double>& out) const { out.clear(); }
  // What the model measured during the scenario's short k (faults.shorts order) so far;
  // none from a model without a circuit.
  virtual std::optional<ShortMeasurement> short_measurement(std::size_t k) const {
    (void)k;
    return std::nullopt;
  }
  // An on-demand short at the scenario's fault point `point` (faults.fault_points order)
  // over request.window; its measurement is short_measurement(faults.shorts.size() + point).
  // Returns why it cannot be applied ("" when it will be).
  virtual std::string start_short(std::size_t point, const ShortCircuitConfig& request) {
    (void)point;
    (void)request;
    return "the plant model has no circuit to short";
  }
};

}  // namespace nmg::sim
