#include "nmg/models/emt_plant_params.h"

#include <cmath>
#include <filesystem>

#include "nmg/core/input_error.h"
#include "nmg/models/model_parameters.h"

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

// The layout's: IBR k + 1 in microgrid k, breaker k + 1 its breaker k (the scenario's ids
// are derived so). The EMT plant builds every inverter alike, from one rating and voltage.
void use_layout(const Scenario& s, emt_plant::EmtPlantConfig& c) {
  if (!s.layout) {
    throw InputError(s.source_file, "layout", "is required with plant.model: emt (the NMG layout file: the "
                                              "microgrids, their inverters and breakers; docs/feeder.md)");
  }
  c.use_layout(*s.layout);
  const feeder::NmgLayout& l = c.layout;
  const double rating_kva = l.microgrids.front().rating_kva;
  for (std::size_t k = 0; k < l.microgrids.size(); ++k) {
    const feeder::Microgrid& mg = l.microgrids[k];
    const std::string at = "microgrids[" + std::to_string(k) + "].inverter";
    if (mg.rating_kva != rating_kva) {
      throw InputError(l.source_file, l.where(at + ".rating_kva"),
                       "the EMT plant builds every inverter alike: all ratings must be equal (" + mg.name + " has " +
                           std::to_string(mg.rating_kva) + " kVA, " + l.microgrids.front().name + " " +
                           std::to_string(rating_kva) + " kVA)");
    }
    if (std::abs(mg.transformer.lv_kv * 1.0e3 - c.inverter.rating.v_ll_rms) > 1e-9 * c.inverter.rating.v_ll_rms) {
      throw InputError(l.source_file, l.where(at + ".transformer.lv_kv"),
                       "must be the inverters' rated voltage, " + std::to_string(c.inverter.rating.v_ll_rms) +
                           " V line to line (plant.emt.inverter)");
    }
  }
  c.inverter.rating.rated_va = rating_kva * 1.0e3;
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
  use_layout(s, c);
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
