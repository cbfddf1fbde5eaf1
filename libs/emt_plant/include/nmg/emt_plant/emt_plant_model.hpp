#pragma once
// The EMT plant behind the plant process: the islanded IEEE 123 NMG with one grid-forming
// inverter per microgrid, advanced one control period at a time with the agents' references
// held over the period.
//
//   EmtPlantModel plant(config);                 // zero state: a black start
//   plant.apply_command({.ibr_id = 1, .omega_rad_s = w, .v_peak_v = v, .delta_rad = d});
//   plant.set_breaker(3, true);                  // 18-135, applied at the next step
//   plant.advance(t, t + period);                // period / emt_step EMT steps, no allocation
//   MeasurementData m = plant.measure(1);
//
// A numerical failure (singular matrix, NaN or infinity in the solution or a measurement)
// throws EmtPlantError naming the simulated time; the model is unusable afterwards.

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "nmg/emt/simulation.hpp"
#include "nmg/emt_plant/breaker_current_meter.hpp"
#include "nmg/emt_plant/closing_monitor.hpp"
#include "nmg/emt_plant/emt_plant_config.hpp"
#include "nmg/emt_plant/plant_circuit.hpp"
#include "nmg/emt_plant/short_circuit_monitor.hpp"
#include "nmg/emt_plant/tie_voltage_meter.hpp"
#include "nmg/sim/plant_model.h"

namespace nmg::emt_plant {

class EmtPlantError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class EmtPlantModel final : public sim::PlantModel {
 public:
  // Throws std::invalid_argument (config), EmtPlantError (the matrix does not factor).
  explicit EmtPlantModel(const EmtPlantConfig& config);
  ~EmtPlantModel() override;

  // breaker_id 1..6 (EmtPlantConfig::breaker_ids); throws std::out_of_range otherwise.
  void set_breaker(std::uint16_t breaker_id, bool closed) override;
  // Throws std::out_of_range for an unknown IBR, std::invalid_argument for a non-finite value.
  void apply_command(const nmg::CommandData& command) override;
  // t_from must be the model's time and t_to - t_from a positive multiple of the EMT step;
  // std::invalid_argument otherwise.
  void advance(SimTimeNs t_from, SimTimeNs t_to) override;
  nmg::MeasurementData measure(std::uint16_t ibr_id) const override;
  // The requested node voltages of the last advance (EmtPlantConfig::waveforms), or null.
  const sim::WaveformSource* waveforms() const override { return waveforms_.get(); }
  // Every closing's figures (closing_monitor.hpp): those whose 100 ms window has run since the
  // last call; with run_ending also those still running, cut short.
  bool measures_closings() const override { return true; }
  std::vector<sim::ClosingMeasurement> take_closing_measurements(bool run_ending) override {
    return closings_->take(run_ending);
  }

  // The one-cycle fundamental RMS of every breaker pole (breaker_current_meter.hpp).
  void breaker_current_rms_a(std::vector<double>& out) const override { currents_->rms_a(out); }
  // Each side's one-cycle voltage magnitude, per unit (tie_voltage_meter.hpp).
  void breaker_side_v_pu(std::vector<double>& out) const override { tie_voltages_->side_v_pu(out); }
  void breaker_side_unbalance(std::vector<double>& out) const override { tie_voltages_->side_unbalance(out); }
  std::optional<sim::ShortMeasurement> short_measurement(std::size_t k) const override {
    return shorts_->measurement(k);
  }
  std::string start_short(std::size_t point, const ShortCircuitConfig& request) override;

  // ibr<i>_p_w, ibr<i>_q_var, ibr<i>_v_peak_v, ibr<i>_f_hz, ibr<i>_theta_rad per IBR.
  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;

  // Inspection (tests, benchmarks).
  SimTimeNs time_ns() const { return simulation_->step_index() * step_ns_; }
  bool breaker_closed(std::uint16_t breaker_id) const;
  const emt::Simulation& simulation() const { return *simulation_; }
  const feeder::AssembledCircuit& circuit() const { return plant_.circuit; }
  const feeder::NmgNetwork& network() const { return plant_.nmg; }
  const inverter::GridFormingInverter& inverter(std::uint16_t ibr_id) const;
  const feeder::InverterSlot& slot(std::uint16_t ibr_id) const;
  const std::vector<IbrPlacement>& ibrs() const { return ibrs_; }

 private:
  std::size_t ibr_index(std::uint16_t ibr_id) const;
  emt::Switch& breaker(std::uint16_t breaker_id) const;
  void run_steps(std::int64_t steps);
  void check_measurements_finite() const;

  std::vector<IbrPlacement> ibrs_;
  std::int64_t step_ns_;
  PlantCircuit plant_;  // handles into simulation_'s components once it owns the circuit
  std::unique_ptr<emt::Simulation> simulation_;
  std::vector<inverter::GridFormingInverter*> inverters_;  // the loop's view of plant_.inverters
  std::vector<int> index_of_ibr_;                         // ibr_id -> index, -1 if none
  std::unique_ptr<WaveformProbe> waveforms_;              // only when requested
  std::unique_ptr<ClosingMonitor> closings_;
  std::unique_ptr<ShortCircuitMonitor> shorts_;
  std::unique_ptr<BreakerCurrentMeter> currents_;
  std::unique_ptr<TieVoltageMeter> tie_voltages_;
};

}  // namespace nmg::emt_plant
