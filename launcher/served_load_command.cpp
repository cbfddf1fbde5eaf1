#include "served_load_command.h"

#include <cstdio>

#include "nmg/core/input_error.h"
#include "nmg/emt_plant/served_load.hpp"
#include "nmg/models/emt_plant_params.h"
#include "nmg/models/model_registry.h"
#include "nmg/scenario/scenario_loader.h"

namespace nmg::launcher {

int served_load_command(const ServedLoadOptions& opt) {
  const Scenario s = load_scenario(opt.scenario);
  if (s.plant_model.name != models::kEmtPlantName) {
    throw InputError(s.source_file, "plant.model", "served-load needs the EMT plant (model: emt)");
  }
  std::vector<emt_plant::ServedLoad> loads;
  try {
    loads = emt_plant::islanded_served_load(models::emt_plant_config(s));
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError(s.source_file, "plant.emt", e.what());
  }
  std::printf("# islanded served load at V* and f*, constant-impedance loads (docs/control.md, \"Setpoints\")\n");
  std::printf("# ibr  microgrid   P_kW     Q_kvar   min V_pcc_pu\n");
  for (const emt_plant::ServedLoad& l : loads) {
    std::printf("# %3u  %-9s %8.1f %8.1f   %.4f\n", l.ibr_id, l.microgrid.c_str(), l.p_w * 1e-3, l.q_var * 1e-3,
                l.v_pcc_pu);
  }
  for (const emt_plant::ServedLoad& l : loads) {
    std::printf("ibr %u: {p_star_kw: %.1f, q_star_kvar: %.1f}\n", l.ibr_id, l.p_w * 1e-3, l.q_var * 1e-3);
  }
  return 0;
}

}  // namespace nmg::launcher
