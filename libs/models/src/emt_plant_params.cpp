#include "nmg/models/emt_plant_params.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "nmg/core/input_error.h"
#include "nmg/models/model_parameters.h"
#include "nmg/network/network.hpp"

namespace nmg::models {

namespace {

// A relative feeder path is taken from the scenario file's folder, so that a
// scenario runs from any working directory.
std::filesystem::path feeder_path(const Scenario& s, const YamlField& f) {
  const std::filesystem::path given = f.as_string();
  const std::filesystem::path path =
      given.is_absolute() ? given : std::filesystem::path(s.source_file).parent_path() / given;
  if (!std::filesystem::is_regular_file(path)) f.fail("feeder file '" + path.string() + "' does not exist");
  return path;
}

// plant.emt.waveforms: {nodes: ["150", "8.1"], every_n_steps: 5, from_s: 3.0, to_s: 3.2}; the
// scalars are declared in emt_plant_parameters(), the node list is read here.
void read_waveform_nodes(const Scenario& s, const YamlField& f, emt_plant::WaveformRequest& w) {
  if (!f.present()) return;
  const YamlField nodes = f.required("nodes");
  nodes.for_each([&](const YamlField& n) { w.nodes.push_back(n.as_string()); });
  if (w.nodes.empty()) nodes.fail("must list at least one bus or bus.phase");
  if (w.to_ns < w.from_ns) f["to_s"].fail("must not be before from_s");
  if (w.from_ns >= s.time.duration_ns) {
    f["from_s"].fail("is at or after the run's end (time.duration_s " + std::to_string(s.time.duration_ns * 1e-9) +
                     "): nothing would be recorded");
  }
}

void place_ibrs(const Scenario& s, emt_plant::EmtPlantConfig& c) {
  c.ibrs.clear();
  const double rating = s.ibrs.front().rating_va;
  for (std::size_t k = 0; k < s.ibrs.size(); ++k) {
    const IbrConfig& i = s.ibrs[k];
    const std::string at = "ibrs[" + std::to_string(k) + "]";
    const std::string mg = "mg" + std::to_string(i.mg);
    auto slot = std::find_if(c.layout.microgrids.begin(), c.layout.microgrids.end(),
                             [&](const feeder::Microgrid& m) { return m.name == mg; });
    if (slot == c.layout.microgrids.end()) {
      throw InputError(s.source_file, at + ".mg", "the EMT plant's NMG layout has no microgrid " + mg);
    }
    if (!i.bus.empty()) slot->pcc_bus = network::to_lower(i.bus);
    if (i.rating_va != rating) {
      throw InputError(s.source_file, at + ".rating_kva", "the EMT plant builds every inverter alike: all "
                                                          "ratings must be equal");
    }
    c.ibrs.push_back({i.id, mg});
  }
  c.inverter.rating.rated_va = rating;
  c.slot.rated_kva = rating / 1.0e3;
}

// Breaker id k is entry k - 1 of breaker_ids, named as in the layout.
void name_breakers(const Scenario& s, emt_plant::EmtPlantConfig& c) {
  c.breaker_ids.assign(s.breakers.size(), "");
  for (std::size_t k = 0; k < s.breakers.size(); ++k) {
    const BreakerConfig& b = s.breakers[k];
    const std::string at = "breakers[" + std::to_string(k) + "]";
    if (b.id > s.breakers.size()) {
      throw InputError(s.source_file, at + ".id", "the EMT plant needs breaker ids 1.." +
                                                      std::to_string(s.breakers.size()));
    }
    const auto found = std::find_if(c.layout.breakers.begin(), c.layout.breakers.end(),
                                    [&](const feeder::InterMgBreaker& l) { return l.name == b.name; });
    if (found == c.layout.breakers.end()) {
      throw InputError(s.source_file, at + ".name", "'" + b.name + "' is not a breaker of the EMT plant's NMG layout");
    }
    // The relays and agents take the scenario's sides, the plant the layout's: they must agree.
    const std::string side_a = "mg" + std::to_string(b.mg_a), side_b = "mg" + std::to_string(b.mg_b);
    if (!((found->mg_a == side_a && found->mg_b == side_b) || (found->mg_a == side_b && found->mg_b == side_a))) {
      throw InputError(s.source_file, at, "breaker '" + b.name + "' joins " + found->mg_a + " and " + found->mg_b +
                                              " in the EMT plant's NMG layout, not " + side_a + " and " + side_b);
    }
    c.breaker_ids[b.id - 1u] = b.name;
  }
}

}  // namespace

emt_plant::EmtPlantConfig emt_plant_config(const Scenario& s) {
  const YamlField f = s.plant_model.section("emt");
  if (!f.present()) throw InputError(s.source_file, "plant.emt", "is required with plant.model: emt");
  emt_plant::EmtPlantConfig c;
  params::read_section(f, emt_plant_parameters(), c, {"waveforms.nodes"});
  c.feeder_master_file = feeder_path(s, f.required("feeder"));
  read_waveform_nodes(s, f["waveforms"], c.waveforms);
  c.emt_step_ns = s.time.emt_step_ns;
  c.control_period_ns = s.time.control_period_ns;
  place_ibrs(s, c);
  name_breakers(s, c);
  for (const ShortCircuitConfig& sc : s.faults.shorts)
    c.shorts.push_back({sc.bus, sc.phases, sc.grounded, sc.r_ohm, sc.r_ground_ohm, sc.window.start_ns, sc.window.end_ns});
  c.fault_points = s.faults.fault_points;
  try {
    c.validate();
  } catch (const std::exception& e) {
    f.fail(e.what());
  }
  return c;
}

}  // namespace nmg::models
