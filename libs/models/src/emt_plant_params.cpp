#include "nmg/models/emt_plant_params.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "nmg/core/input_error.h"
#include "nmg/network/network.hpp"

namespace nmg::models {

namespace {

using inverter::InnerControlParams;

// A relative feeder path is taken from the scenario file's folder, so that a
// scenario runs from any working directory.
std::filesystem::path feeder_path(const Scenario& s, const YamlField& f) {
  const std::filesystem::path given = f.as_string();
  const std::filesystem::path path =
      given.is_absolute() ? given : std::filesystem::path(s.source_file).parent_path() / given;
  if (!std::filesystem::is_regular_file(path)) f.fail("feeder file '" + path.string() + "' does not exist");
  return path;
}

void read_inverter(const YamlField& f, inverter::InverterParams& p) {
  f.allow_keys({"v_dc_v", "carrier_hz", "pq_filter_rad_s", "current_limit_pu", "control_sample_us", "pcc",
                "voltage_bandwidth_rad_s", "voltage_integral_zero_rad_s", "current_bandwidth_rad_s",
                "grid_current_feedforward", "unbalance_notch_hz", "negative_sequence_gain",
                "negative_sequence_quality"});
  InnerControlParams& c = p.control;
  c.voltage_bandwidth_rad_s = f["voltage_bandwidth_rad_s"].as_double_or(c.voltage_bandwidth_rad_s);
  c.voltage_integral_zero_rad_s = f["voltage_integral_zero_rad_s"].as_double_or(c.voltage_integral_zero_rad_s);
  c.current_bandwidth_rad_s = f["current_bandwidth_rad_s"].as_double_or(c.current_bandwidth_rad_s);
  c.grid_current_feedforward = f["grid_current_feedforward"].as_double_or(c.grid_current_feedforward);
  p.measurement.unbalance_notch_hz = f["unbalance_notch_hz"].as_double_or(p.measurement.unbalance_notch_hz);
  if (f["negative_sequence_gain"].present()) c.negative_sequence_gain = f["negative_sequence_gain"].as_double_in(0.0, 100.0);
  if (f["negative_sequence_quality"].present())
    c.negative_sequence_quality = f["negative_sequence_quality"].as_double_in(0.1, 100.0);
  if (f["v_dc_v"].present()) p.v_dc_v = f["v_dc_v"].as_double_in(1.0, 1.0e5);
  if (f["carrier_hz"].present()) p.pwm.carrier_hz = f["carrier_hz"].as_double_in(100.0, 1.0e6);
  if (f["pq_filter_rad_s"].present()) p.measurement.pq_filter_rad_s = f["pq_filter_rad_s"].as_double_in(0.1, 1.0e5);
  if (f["current_limit_pu"].present()) p.control.current_limit_pu = f["current_limit_pu"].as_double_in(0.1, 10.0);
  if (f["control_sample_us"].present()) p.control.sample_period_s = 1.0e-6 * f["control_sample_us"].as_double_in(0.1, 1.0e5);
  const std::string pcc = f["pcc"].as_string_or("filter_capacitor");
  if (pcc == "filter_capacitor") p.pcc = inverter::PccPoint::filter_capacitor;
  else if (pcc == "lv_terminal") p.pcc = inverter::PccPoint::lv_terminal;
  else f["pcc"].fail("must be filter_capacitor or lv_terminal, not '" + pcc + "'");
}

void read_slot(const YamlField& f, feeder::SlotOptions& o) {
  f.allow_keys({"x_percent", "r_percent"});
  if (f["x_percent"].present()) o.x_percent = f["x_percent"].as_double_in(0.01, 50.0);
  if (f["r_percent"].present()) o.r_percent = f["r_percent"].as_double_in(0.0, 50.0);
}

// plant.emt.waveforms: {nodes: ["150", "8.1"], every_n_steps: 5, from_s: 3.0, to_s: 3.2}
void read_waveforms(const Scenario& s, const YamlField& f, emt_plant::WaveformRequest& w) {
  if (!f.present()) return;
  f.allow_keys({"nodes", "every_n_steps", "from_s", "to_s"});
  const YamlField nodes = f.required("nodes");
  nodes.for_each([&](const YamlField& n) { w.nodes.push_back(n.as_string()); });
  if (w.nodes.empty()) nodes.fail("must list at least one bus or bus.phase");
  if (f["every_n_steps"].present()) w.every_n_steps = static_cast<int>(f["every_n_steps"].as_int_in(1, 1000000));
  if (f["from_s"].present()) w.from_ns = std::llround(1e9 * f["from_s"].as_double_in(0.0, 1.0e6));
  if (f["to_s"].present()) w.to_ns = std::llround(1e9 * f["to_s"].as_double_in(0.0, 1.0e6));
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
  if (!s.plant_emt) throw InputError(s.source_file, "plant.emt", "is required with plant.model: emt");
  const YamlField& f = *s.plant_emt;
  f.allow_keys({"feeder", "bridge", "regulator_taps", "inverter", "transformer", "min_rcond", "switching_damping",
                "waveforms"});
  emt_plant::EmtPlantConfig c;
  c.feeder_master_file = feeder_path(s, f.required("feeder"));
  const std::string bridge = f["bridge"].as_string_or("averaged");
  if (bridge == "averaged") c.bridge = inverter::BridgeModel::averaged;
  else if (bridge == "switching") c.bridge = inverter::BridgeModel::switching;
  else f["bridge"].fail("must be averaged or switching, not '" + bridge + "'");
  if (f["regulator_taps"].present()) {
    try {
      c.regulator_taps = network::parse_tap_steps(f["regulator_taps"].as_string());
    } catch (const std::exception& e) {
      f["regulator_taps"].fail(e.what());
    }
  }
  read_inverter(f["inverter"], c.inverter);
  read_slot(f["transformer"], c.slot);
  read_waveforms(s, f["waveforms"], c.waveforms);
  if (f["min_rcond"].present()) c.min_rcond = f["min_rcond"].as_double_in(0.0, 1.0);
  const std::string damping = f["switching_damping"].as_string_or("critical_damping_adjustment");
  if (damping == "critical_damping_adjustment") c.switching_damping = emt::SwitchingDamping::critical_damping_adjustment;
  else if (damping == "none") c.switching_damping = emt::SwitchingDamping::none;
  else f["switching_damping"].fail("must be critical_damping_adjustment or none, not '" + damping + "'");
  c.emt_step_ns = s.time.emt_step_ns;
  c.control_period_ns = s.time.control_period_ns;
  place_ibrs(s, c);
  name_breakers(s, c);
  for (const ShortCircuitConfig& sc : s.faults.shorts)
    c.shorts.push_back({sc.bus, sc.phases, sc.grounded, sc.r_ohm, sc.r_ground_ohm, sc.window.start_ns, sc.window.end_ns});
  try {
    c.validate();
  } catch (const std::exception& e) {
    f.fail(e.what());
  }
  return c;
}

}  // namespace nmg::models
