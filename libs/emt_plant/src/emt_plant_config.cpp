#include "nmg/emt_plant/emt_plant_config.hpp"

#include <set>
#include <stdexcept>

namespace nmg::emt_plant {

network::TapSteps published_regulator_taps() { return network::ieee123_published_taps(); }

void EmtPlantConfig::use_layout(feeder::NmgLayout nmg_layout) {
  layout = std::move(nmg_layout);
  ibrs.clear();
  for (std::size_t k = 0; k < layout.microgrids.size(); ++k)
    ibrs.push_back({static_cast<std::uint16_t>(k + 1), layout.microgrids[k].name});
  breaker_ids.clear();
  for (const feeder::InterMgBreaker& b : layout.breakers) breaker_ids.push_back(b.name);
}

void EmtPlantConfig::validate() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument("EmtPlantConfig: " + what); };
  if (emt_step_ns <= 0) fail("emt_step_ns must be > 0, got " + std::to_string(emt_step_ns));
  if (control_period_ns <= 0 || control_period_ns % emt_step_ns != 0)
    fail("emt_step_ns " + std::to_string(emt_step_ns) + " must divide control_period_ns " +
         std::to_string(control_period_ns));
  if (ibrs.empty()) fail("ibrs is empty");
  std::set<std::uint16_t> ids;
  std::set<std::string> mgs;
  for (const IbrPlacement& p : ibrs) {
    if (p.ibr_id == 0) fail("ibr_id 0 (ids start at 1)");
    if (!ids.insert(p.ibr_id).second) fail("ibr_id " + std::to_string(p.ibr_id) + " listed twice");
    if (!mgs.insert(p.microgrid).second) fail("microgrid " + p.microgrid + " has two IBRs (one slot per microgrid)");
    layout.microgrid(p.microgrid);  // throws std::out_of_range naming it
  }
  std::set<std::string> names;
  for (const std::string& b : breaker_ids) {
    if (!names.insert(b).second) fail("breaker " + b + " listed twice in breaker_ids");
    layout.breaker(b);
  }
  if (waveforms.every_n_steps < 1) fail("waveforms.every_n_steps must be >= 1");
  if (waveforms.from_ns > waveforms.to_ns) fail("waveforms: the window ends before it starts");
  inverter.validate();
}

}  // namespace nmg::emt_plant
