#include "nmg/models/paper_params.h"

#include <algorithm>
#include <numbers>

#include "nmg/core/input_error.h"

namespace nmg::models {

namespace {

constexpr double kNsPerMs = 1.0e6;
constexpr double kNsPerS = 1.0e9;

std::size_t ibr_index(const Scenario& s, std::uint16_t ibr_id) {
  for (std::size_t k = 0; k < s.ibrs.size(); ++k) {
    if (s.ibrs[k].id == ibr_id) return k;
  }
  throw InputError(s.source_file, "ibrs", "no IBR with id " + std::to_string(ibr_id));
}

void read_droop(const YamlField& f, control::DroopParams& d) {
  f.allow_keys({"m_rad_s_per_w", "n_v_per_var", "f_star_hz"});
  d.m_rad_s_per_w = f["m_rad_s_per_w"].as_double_or(d.m_rad_s_per_w);
  d.n_v_per_var = f["n_v_per_var"].as_double_or(d.n_v_per_var);
  if (f["f_star_hz"].present()) d.omega_star_rad_s = 2.0 * std::numbers::pi * f["f_star_hz"].as_double_in(1.0, 1000.0);
}

void read_dapi(const YamlField& f, control::DapiParams& d) {
  f.allow_keys({"enabled", "k_s", "eta", "kappa_s", "xi", "a_gain", "b_gain_v"});
  if (f["k_s"].present()) d.k_s = f["k_s"].as_double_in(1.0e-6, 1.0e6);
  d.eta = f["eta"].as_double_or(d.eta);
  if (f["kappa_s"].present()) d.kappa_s = f["kappa_s"].as_double_in(1.0e-6, 1.0e6);
  d.xi = f["xi"].as_double_or(d.xi);
  d.a_gain = f["a_gain"].as_double_or(d.a_gain);
  d.b_gain_v = f["b_gain_v"].as_double_or(d.b_gain_v);
  // Without DAPI (paper Sec. IV, last sentence) the secondary states stay 0:
  // primary droop alone, no frequency or voltage restoration, no Q consensus.
  if (!f["enabled"].as_bool_or(true)) d.eta = d.xi = d.a_gain = d.b_gain_v = 0.0;
}

void read_sync_check(const YamlField& f, control::SyncCheckLocalParams& c) {
  f.allow_keys({"max_frequency_error_hz", "max_voltage_error_percent", "max_phase_sum_deg", "dwell_s"});
  if (f["max_frequency_error_hz"].present()) c.max_frequency_error_hz = f["max_frequency_error_hz"].as_double_in(0.0, 10.0);
  if (f["max_voltage_error_percent"].present()) {
    c.max_voltage_error_fraction = 0.01 * f["max_voltage_error_percent"].as_double_in(0.0, 100.0);
  }
  if (f["max_phase_sum_deg"].present()) {
    c.max_phase_sum_rad = control::degrees_to_radians(f["max_phase_sum_deg"].as_double_in(0.0, 360.0));
  }
  if (f["dwell_s"].present()) c.dwell_ns = f["dwell_s"].as_duration_ns(kNsPerS);
}

// The scenario's agents.paper section, or an absent field (all defaults).
YamlField agents_section(const Scenario& s) {
  return s.agents_paper ? *s.agents_paper : YamlField(s.source_file, "agents.paper", YAML::Node());
}

}  // namespace

std::size_t mg_count(const Scenario& s) {
  std::uint16_t highest = 0;
  for (const MicrogridConfig& m : s.microgrids) highest = std::max(highest, m.id);
  return highest;
}

control::IbrControllerParams paper_controller_params(const Scenario& s, std::uint16_t ibr_id) {
  const std::size_t index = ibr_index(s, ibr_id);
  const IbrConfig& ibr = s.ibrs[index];
  const std::string at = "ibrs[" + std::to_string(index) + "]";
  if (!ibr.p_star_w || !ibr.q_star_var) {
    throw InputError(s.source_file, at, "needs p_star_kw and q_star_kvar with agents.model: paper "
                                        "(the islanded setpoints: the MG's served load, paper Sec. IV)");
  }
  control::IbrControllerParams p;
  p.id = ibr.mg;
  p.islanded = {.p_star_w = *ibr.p_star_w, .q_star_var = *ibr.q_star_var, .s_rated_va = ibr.rating_va};
  p.q_rated_var = ibr.rating_va;  // Q_i^r of eq. (7): rated reactive power (brief)
  p.control_period_ns = s.time.control_period_ns;

  const YamlField f = agents_section(s);
  f.allow_keys({"droop", "dapi", "phase_consensus", "soft_start_s", "v_star_v", "sync_check",
                "consensus_max_age_ms", "sync_flag_max_age_ms", "hand_over_setpoints", "setpoints_from"});
  read_droop(f["droop"], p.droop);
  read_dapi(f["dapi"], p.dapi);
  f["phase_consensus"].allow_keys({"d_gain_per_s"});
  p.phase.d_gain_per_s = f["phase_consensus"]["d_gain_per_s"].as_double_or(p.phase.d_gain_per_s);
  if (f["soft_start_s"].present()) p.soft_start.ramp_ns = f["soft_start_s"].as_duration_ns(kNsPerS);
  if (f["v_star_v"].present()) p.soft_start.v_nominal_v = f["v_star_v"].as_double_in(1.0, 1.0e6);
  read_sync_check(f["sync_check"], p.sync_local);
  if (f["consensus_max_age_ms"].present()) p.consensus_max_age_ns = f["consensus_max_age_ms"].as_duration_ns(kNsPerMs);
  if (f["sync_flag_max_age_ms"].present()) p.sync_flag_max_age_ns = f["sync_flag_max_age_ms"].as_duration_ns(kNsPerMs);
  p.hand_over_setpoints = f["hand_over_setpoints"].as_bool_or(p.hand_over_setpoints);
  return p;
}

SetpointSource paper_setpoint_source(const Scenario& s) {
  const YamlField f = agents_section(s)["setpoints_from"];
  const std::string source = f.as_string_or("consensus");
  if (source == "consensus") return SetpointSource::consensus;
  if (source == "scenario") return SetpointSource::scenario;
  f.fail("must be consensus or scenario, not '" + source + "'");
}

control::RelayLogicParams paper_relay_params(const Scenario& s) {
  control::RelayLogicParams p;
  if (!s.relays_paper) return p;
  const YamlField& f = *s.relays_paper;
  f.allow_keys({"sync_max_age_ms"});
  if (f["sync_max_age_ms"].present()) p.sync_max_age_ns = f["sync_max_age_ms"].as_duration_ns(kNsPerMs);
  return p;
}

}  // namespace nmg::models
