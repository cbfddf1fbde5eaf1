#include "nmg/emt_plant/emt_plant_model.hpp"

#include <cmath>
#include <complex>
#include <numbers>

#include "nmg/emt/errors.hpp"

namespace nmg::emt_plant {
namespace {

const std::complex<double> kPccToCapacitorUnbalance = std::polar(1.0, std::numbers::pi / 3.0);

std::string at_time(SimTimeNs t_ns) { return "EMT plant at t = " + std::to_string(t_ns) + " ns: "; }

}  // namespace

EmtPlantModel::EmtPlantModel(const EmtPlantConfig& config)
    : ibrs_(config.ibrs), step_ns_(config.emt_step_ns), plant_(build_plant_circuit(config)) {
  try {
    simulation_ = std::make_unique<emt::Simulation>(
        std::move(plant_.circuit.circuit),
        emt::SimulationOptions{.step_s = static_cast<double>(step_ns_) * 1e-9,
                               .min_rcond = config.min_rcond,
                               .switching_damping = config.switching_damping});
  } catch (const emt::SolverError& e) {
    throw EmtPlantError(at_time(0) + "building the network matrix: " + e.what());
  }
  simulation_->initialize_zero_state();
  for (auto& inv : plant_.inverters) {
    inv->initialize_zero();  // black start: the agents' soft start ramps V* from 0
    inverters_.push_back(inv.get());
  }
  if (config.waveforms.enabled()) {
    waveforms_ = std::make_unique<WaveformProbe>(
        resolve_waveform_channels(plant_.circuit.description, config.waveforms.nodes), config.waveforms, step_ns_,
        config.control_period_ns);
  }
  std::vector<PowerMeter> meters;
  for (std::size_t k = 0; k < ibrs_.size(); ++k) meters.push_back({ibrs_[k].ibr_id, &inverters_[k]->measurements().p_w});
  const std::vector<BreakerPoles> poles = breaker_poles(plant_, config.breaker_ids);
  currents_ = std::make_unique<BreakerCurrentMeter>(poles, step_ns_, plant_.circuit.description.frequency_hz);
  tie_voltages_ = std::make_unique<TieVoltageMeter>(poles, step_ns_, plant_.circuit.description.frequency_hz);
  closings_ = std::make_unique<ClosingMonitor>(poles, std::move(meters), step_ns_,
                                               plant_.circuit.description.frequency_hz);
  std::vector<BridgeCurrent> bridges;
  for (std::size_t k = 0; k < ibrs_.size(); ++k)
    bridges.push_back({ibrs_[k].ibr_id, &inverters_[k]->handles().bridge->current_a(),
                       inverters_[k]->params().rating.i_peak_a()});
  shorts_ = std::make_unique<ShortCircuitMonitor>(
      plant_.shorts, std::move(bridges), samples_per_cycle(step_ns_, plant_.circuit.description.frequency_hz));
  for (std::size_t k = 0; k < ibrs_.size(); ++k) {
    const std::size_t id = ibrs_[k].ibr_id;
    if (index_of_ibr_.size() <= id) index_of_ibr_.resize(id + 1, -1);
    index_of_ibr_[id] = static_cast<int>(k);
  }
}

EmtPlantModel::~EmtPlantModel() = default;

std::size_t EmtPlantModel::ibr_index(std::uint16_t ibr_id) const {
  if (ibr_id >= index_of_ibr_.size() || index_of_ibr_[ibr_id] < 0)
    throw std::out_of_range("EMT plant: no IBR with id " + std::to_string(ibr_id));
  return static_cast<std::size_t>(index_of_ibr_[ibr_id]);
}

emt::Switch& EmtPlantModel::breaker(std::uint16_t breaker_id) const {
  if (breaker_id < 1 || breaker_id > plant_.breakers.size())
    throw std::out_of_range("EMT plant: no breaker with id " + std::to_string(breaker_id) + " (1.." +
                            std::to_string(plant_.breakers.size()) + ")");
  return *plant_.breakers[breaker_id - 1u];
}

void EmtPlantModel::set_breaker(std::uint16_t breaker_id, bool closed) {
  emt::Switch& sw = breaker(breaker_id);
  if (sw.closed() == closed) return;  // no refactor for a repeat
  closings_->breaker_changed(breaker_id - 1u, closed, simulation_->step_index());
  simulation_->set_switch(sw, closed);
}

std::string EmtPlantModel::start_short(std::size_t point, const ShortCircuitConfig& request) {
  if (point >= plant_.shorts.size() - plant_.shorts.scheduled_count())
    return "bus " + request.bus + " is not a declared fault point";
  return plant_.shorts.start_on_demand(point, {request.bus, request.phases, request.grounded, request.r_ohm,
                                               request.r_ground_ohm, request.window.start_ns, request.window.end_ns});
}

bool EmtPlantModel::breaker_closed(std::uint16_t breaker_id) const { return breaker(breaker_id).closed(); }

void EmtPlantModel::apply_command(const nmg::CommandData& command) {
  inverter::GridFormingInverter& inv = *inverters_[ibr_index(command.ibr_id)];
  if (!std::isfinite(command.omega_rad_s) || !std::isfinite(command.v_peak_v) || !std::isfinite(command.delta_rad))
    throw std::invalid_argument(at_time(time_ns()) + "non-finite command for IBR " + std::to_string(command.ibr_id));
  inv.set_references(command.omega_rad_s, command.v_peak_v, command.delta_rad);
  // The command's unbalance is at the PCC (4.16 kV); the slot transformer's HV side leads
  // its LV side by 30 deg in positive sequence and lags by 30 deg in negative sequence
  // (feeder::SlotOptions), so V2/V1 at the capacitor is the PCC's turned by +60 deg.
  const std::complex<double> unbalance_pcc(command.unbalance_re, command.unbalance_im);
  if (!std::isfinite(unbalance_pcc.real()) || !std::isfinite(unbalance_pcc.imag()))
    throw std::invalid_argument(at_time(time_ns()) + "non-finite unbalance command for IBR " +
                                std::to_string(command.ibr_id));
  inv.set_unbalance_reference(unbalance_pcc * kPccToCapacitorUnbalance);
}

void EmtPlantModel::advance(SimTimeNs t_from, SimTimeNs t_to) {
  if (t_from != time_ns())
    throw std::invalid_argument(at_time(time_ns()) + "advance from " + std::to_string(t_from) + " ns");
  if (t_to <= t_from || (t_to - t_from) % step_ns_ != 0)
    throw std::invalid_argument(at_time(time_ns()) + "advance to " + std::to_string(t_to) +
                                " ns is not a whole number of " + std::to_string(step_ns_) + " ns steps");
  if (waveforms_) waveforms_->begin_advance((t_to - t_from) / step_ns_);
  try {
    run_steps((t_to - t_from) / step_ns_);
  } catch (const emt::SolverError& e) {
    throw EmtPlantError(at_time(time_ns()) + e.what());
  }
  check_measurements_finite();
}

// The hot loop: no allocation (the engine's step and the inverters' calls do not allocate).
void EmtPlantModel::run_steps(std::int64_t steps) {
  for (std::int64_t k = 0; k < steps; ++k) {
    const double t_s = simulation_->time_s();
    plant_.shorts.apply_due(*simulation_);
    for (inverter::GridFormingInverter* inv : inverters_) inv->before_step(t_s);
    simulation_->step();
    for (inverter::GridFormingInverter* inv : inverters_) inv->after_step(*simulation_);
    if (waveforms_) waveforms_->sample(*simulation_);
    closings_->after_step(*simulation_);
    shorts_->after_step();
    currents_->after_step(simulation_->step_index());
    tie_voltages_->after_step(*simulation_);
  }
}

// The solution is checked every step by the engine; a controller state can still go
// non-finite between samples (e.g. a NaN reference), so the published values are checked too.
void EmtPlantModel::check_measurements_finite() const {
  for (std::size_t k = 0; k < inverters_.size(); ++k) {
    const inverter::Measurements& m = inverters_[k]->measurements();
    if (!std::isfinite(m.p_w) || !std::isfinite(m.q_var) || !std::isfinite(m.v_peak_v) ||
        !std::isfinite(m.omega_rad_s) || !std::isfinite(m.theta_rad))
      throw EmtPlantError(at_time(time_ns()) + "non-finite measurement of IBR " + std::to_string(ibrs_[k].ibr_id));
  }
}

nmg::MeasurementData EmtPlantModel::measure(std::uint16_t ibr_id) const {
  const inverter::Measurements& m = inverters_[ibr_index(ibr_id)]->measurements();
  return {.ibr_id = ibr_id, .p_w = m.p_w, .q_var = m.q_var, .v_peak_v = m.v_peak_v, .omega_rad_s = m.omega_rad_s,
          .theta_rad = m.theta_rad};
}

std::vector<std::string> EmtPlantModel::record_columns() const {
  std::vector<std::string> out;
  for (const IbrPlacement& p : ibrs_)
    for (const char* q : {"p_w", "q_var", "v_peak_v", "f_hz", "theta_rad"})
      out.push_back("ibr" + std::to_string(p.ibr_id) + "_" + q);
  return out;
}

void EmtPlantModel::record_values(std::vector<double>& out) const {
  for (const inverter::GridFormingInverter* inv : inverters_) {
    const inverter::Measurements& m = inv->measurements();
    out.insert(out.end(), {m.p_w, m.q_var, m.v_peak_v, m.frequency_hz, m.theta_rad});
  }
}

const inverter::GridFormingInverter& EmtPlantModel::inverter(std::uint16_t ibr_id) const {
  return *inverters_[ibr_index(ibr_id)];
}

const feeder::InverterSlot& EmtPlantModel::slot(std::uint16_t ibr_id) const { return plant_.slots[ibr_index(ibr_id)]; }

}  // namespace nmg::emt_plant
