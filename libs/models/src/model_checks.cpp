#include "nmg/models/model_checks.h"

#include <map>

#include "nmg/core/input_error.h"
#include "nmg/emt_plant/plant_circuit.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/paper_params.h"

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

void check_emt_plant(const Scenario& s) {
  const emt_plant::EmtPlantConfig config = emt_plant_config(s);
  try {
    (void)emt_plant::build_plant_circuit(config);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(s.source_file, "plant.emt", e.what());
  }
}

}  // namespace

void check_models(const Scenario& s) {
  if (s.agent_model == AgentModelKind::Paper) {
    check_one_ibr_per_mg(s);
    for (const IbrConfig& i : s.ibrs) (void)paper_controller_params(s, i.id);
    (void)paper_setpoint_source(s);
  }
  if (s.relay_model == RelayModelKind::Paper) (void)paper_relay_params(s);
  if (s.plant_model == PlantModelKind::Emt) check_emt_plant(s);
}

}  // namespace nmg::models
