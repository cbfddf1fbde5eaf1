#include "nmg/models/model_checks.h"

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>

#include "nmg/core/input_error.h"
#include "nmg/emt_plant/plant_circuit.hpp"
#include "nmg/feeder/layout_check.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/model_registry.h"
#include "nmg/models/paper_params.h"
#include "nmg/network/opendss_reader.hpp"
#include "nmg/network/regulators.hpp"
#include "nmg/sim/plant_nominal.h"

namespace nmg::models {

namespace {

void check_one_ibr_per_mg(const Scenario& s) {
  std::map<std::uint16_t, std::uint16_t> ibr_of_mg;
  for (std::size_t k = 0; k < s.ibrs.size(); ++k) {
    const auto [it, fresh] = ibr_of_mg.emplace(s.ibrs[k].mg, s.ibrs[k].id);
    if (!fresh) {
      throw InputError(s.source_file, "ibrs[" + std::to_string(k) + "].mg",
                       "microgrid " + std::to_string(s.ibrs[k].mg) + " already has IBR " +
                           std::to_string(it->second) + ": the paper's controller is one IBR per microgrid");
    }
  }
}

// The feeder with the scenario's taps, each problem named at the field that caused it: the
// feeder file (its error names the OpenDSS file and line) or the taps.
network::Network read_feeder(const Scenario& s, const emt_plant::EmtPlantConfig& config) {
  network::Network net;
  try {
    net = network::read_opendss(config.feeder_master_file);
  } catch (const network::DssError& e) {
    throw InputError(s.source_file, "plant.emt.feeder", e.what());
  }
  try {
    network::set_regulator_taps(net, config.regulator_taps);
  } catch (const std::invalid_argument& e) {
    throw InputError(s.source_file, "plant.emt.regulator_taps", e.what());
  }
  return net;
}

// The layout against the feeder (nmg validate): each problem at its field of the layout file,
// the first as the error's field and the others listed after it.
void check_layout(const emt_plant::EmtPlantConfig& config, const network::Network& net) {
  const feeder::NmgLayout& layout = config.layout;
  const std::vector<feeder::LayoutProblem> problems = feeder::layout_problems(net, layout);
  if (problems.empty()) return;
  std::string text = problems.front().text + " (feeder " + config.feeder_master_file.string() + ")";
  for (std::size_t k = 1; k < problems.size(); ++k) text += "\n  and " + problems[k].where(layout);
  throw InputError(layout.source_file, layout.where(problems.front().field), text);
}

}  // namespace

void check_emt_plant(const Scenario& s) {
  const emt_plant::EmtPlantConfig config = emt_plant_config(s);
  check_layout(config, read_feeder(s, config));
  try {
    const emt_plant::PlantCircuit plant = emt_plant::build_plant_circuit(config);
    (void)emt_plant::resolve_waveform_channels(plant.circuit.description, config.waveforms.nodes);
  } catch (const InputError&) {
    throw;
  } catch (const emt_plant::ShortCircuitError& e) {
    throw InputError(s.source_file, "faults[" + std::to_string(s.faults.shorts.at(e.index).fault_index) + "].short",
                     e.what());
  } catch (const emt_plant::FaultPointError& e) {
    throw InputError(s.source_file, "fault_points[" + std::to_string(e.index) + "]", e.what());
  } catch (const emt_plant::WaveformNodeError& e) {
    throw InputError(s.source_file, "plant.emt.waveforms.nodes[" + std::to_string(e.index) + "]", e.what());
  } catch (const std::exception& e) {
    throw InputError(s.source_file, "plant.emt", e.what());
  }
}

namespace {

// The droop's omega* must be the frequency the plant's inverters are built
// for: the agents' references are deviations from it, and a different one
// shifts every IBR's frequency and makes Table I's |f - f*| unreachable.
void check_omega_star(const Scenario& s, const control::DroopParams& p) {
  const double plant_hz = s.plant_model.name == kEmtPlantName ? emt_plant_config(s).inverter.rating.frequency_hz
                                                               : sim::kNominalOmega / (2.0 * std::numbers::pi);
  const double f_star_hz = p.omega_star_rad_s / (2.0 * std::numbers::pi);
  if (std::abs(f_star_hz - plant_hz) > 1e-9 * plant_hz) {
    std::ostringstream problem;
    problem << "is " << f_star_hz << " Hz, but the plant's inverters are built for " << plant_hz
            << " Hz: f* must be the plant's nominal frequency";
    throw InputError(s.source_file, "agents.paper.droop.f_star_hz", problem.str());
  }
}

// A section that names no registered model is a misspelt field.
template <class Entry>
void check_sections(const ModelChoice& choice, const std::vector<Entry>& entries) {
  std::vector<std::string> allowed = choice.own_keys;
  for (const Entry& e : entries) allowed.push_back(e.name);
  choice.map.allow_keys(allowed);
}

}  // namespace

// The stand-in plant has no circuit to short.
void check_standin_plant(const Scenario& s) {
  if (!s.faults.fault_points.empty())
    throw InputError(s.source_file, "fault_points", "needs plant.model: emt (the stand-in plant has no circuit to short)");
  if (s.faults.shorts.empty()) return;
  throw InputError(s.source_file, "faults[" + std::to_string(s.faults.shorts.front().fault_index) + "].short",
                   "needs plant.model: emt (the stand-in plant has no circuit to short)");
}

void check_paper_agents(const Scenario& s) {
  check_one_ibr_per_mg(s);
  // Each IBR's own values (setpoints, Q* share); omega* is the section's, one for all.
  for (const IbrConfig& i : s.ibrs) (void)paper_controller_params(s, i.id);
  check_omega_star(s, paper_agent_section(s).controller.droop);
}

void check_paper_relays(const Scenario& s) { (void)paper_relay_section(s); }

void check_models(const Scenario& s) {
  check_sections(s.plant_model, plant_models());
  check_sections(s.agent_model, agent_models());
  check_sections(s.relay_model, relay_models());
  // The controllers' checks first: they name the scenario's own fields, where
  // the plant's circuit build would report the same mistake as its symptom.
  chosen_model(agent_models(), s.agent_model).check(s);
  chosen_model(relay_models(), s.relay_model).check(s);
  chosen_model(plant_models(), s.plant_model).check(s);
}

}  // namespace nmg::models
