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

// A gain read in [lo, hi], or the default when absent.
void read_gain(const YamlField& f, double lo, double hi, double& value) {
  if (f.present()) value = f.as_double_in(lo, hi);
}

// Ranges (docs/scenario.md): the integrator time constants k_s and kappa_s
// positive; every weight non-negative, as a negative one turns eqs. (6)-(7)
// from restoring and averaging into diverging; the upper bounds are a
// thousand times the defaults' order, far past where the scheme still
// synchronizes (docs/results.md), to catch unit slips (kV for V, ms for s).
void read_dapi(const YamlField& f, control::DapiParams& d) {
  f.allow_keys({"enabled", "k_s", "eta", "kappa_s", "xi", "a_gain", "b_gain_v", "q_ratio_base"});
  read_gain(f["k_s"], 1.0e-6, 1.0e6, d.k_s);
  read_gain(f["eta"], 0.0, 1.0e3, d.eta);
  read_gain(f["kappa_s"], 1.0e-6, 1.0e6, d.kappa_s);
  read_gain(f["xi"], 0.0, 1.0e3, d.xi);
  read_gain(f["a_gain"], 0.0, 1.0e3, d.a_gain);
  read_gain(f["b_gain_v"], 0.0, 1.0e3, d.b_gain_v);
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

// Q_i* of eq. (7)'s b-term (dapi.q_ratio_base): `connected_share` (default,
// the paper's Q_i/Q_i*) is the IBR's participation share of the whole NMG's
// islanded Q*, alpha_i sum_j Q*_j with alpha_i = S_i / sum_j S_j, the Q it
// carries once every MG is connected; `rated` is Q_rated = S_i (the earlier
// reading of the brief). Constant either way (see ibr_controller.h).
double q_ratio_base_var(const Scenario& s, const YamlField& dapi, const IbrConfig& ibr) {
  const YamlField f = dapi["q_ratio_base"];
  const std::string base = f.as_string_or("connected_share");
  if (base == "rated") return ibr.rating_va;
  if (base != "connected_share") f.fail("must be connected_share or rated, not '" + base + "'");
  double q_total_var = 0.0, s_total_va = 0.0;
  for (const IbrConfig& i : s.ibrs) {
    q_total_var += i.q_star_var.value_or(0.0);
    s_total_va += i.rating_va;
  }
  const double share_var = ibr.rating_va / s_total_va * q_total_var;
  if (!(share_var > 0.0)) {
    f.fail("IBR " + std::to_string(ibr.id) + "'s share of the islanded Q* of every MG is " +
           std::to_string(share_var) + " var: Q_i/Q_i* needs Q_i* > 0; use q_ratio_base: rated");
  }
  return share_var;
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
  p.control_period_ns = s.time.control_period_ns;

  const YamlField f = agents_section(s);
  f.allow_keys({"droop", "dapi", "phase_consensus", "soft_start_s", "v_star_v", "sync_check",
                "consensus_max_age_ms", "sync_flag_max_age_ms", "hand_over_setpoints", "setpoints_from"});
  read_droop(f["droop"], p.droop);
  read_dapi(f["dapi"], p.dapi);
  p.q_ratio_base_var = q_ratio_base_var(s, f["dapi"], ibr);
  f["phase_consensus"].allow_keys({"d_gain_per_s"});
  read_gain(f["phase_consensus"]["d_gain_per_s"], 0.0, 1.0e3, p.phase.d_gain_per_s);
  if (f["soft_start_s"].present()) p.soft_start.ramp_ns = f["soft_start_s"].as_duration_ns(kNsPerS);
  if (f["v_star_v"].present()) p.soft_start.v_nominal_v = f["v_star_v"].as_double_in(1.0, 1.0e6);
  read_sync_check(f["sync_check"], p.sync_local);
  // Unset: 2.5 T_com, one lost sample plus half a period of latency (chosen).
  p.consensus_max_age_ns = s.communication.t_com_ns * 5 / 2;
  if (f["consensus_max_age_ms"].present()) p.consensus_max_age_ns = f["consensus_max_age_ms"].as_duration_ns(kNsPerMs);
  // Consensus comes every T_com: a limit at or below it makes every sample
  // stale before the next arrives, and the sums silently drop their neighbours.
  if (p.consensus_max_age_ns <= s.communication.t_com_ns) {
    f["consensus_max_age_ms"].fail("must exceed T_com (communication.t_com_ms = " +
                                   std::to_string(s.communication.t_com_ns / 1'000'000) + " ms), is " +
                                   std::to_string(p.consensus_max_age_ns / 1'000'000) + " ms");
  }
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

sim::ClosingLimits table1_closing_limits(const Scenario& s) {
  control::SyncCheckLocalParams c;
  read_sync_check(agents_section(s)["sync_check"], c);
  return sim::table1_limits_across_breaker(c.max_frequency_error_hz, 100.0 * c.max_voltage_error_fraction,
                                           c.max_phase_sum_rad * 180.0 / std::numbers::pi);
}

control::RelayLogicParams paper_relay_params(const Scenario& s) {
  control::RelayLogicParams p;
  if (!s.relays_paper) return p;
  const YamlField& f = *s.relays_paper;
  f.allow_keys({"sync_max_age_ms", "overcurrent"});
  if (f["sync_max_age_ms"].present()) p.sync_max_age_ns = f["sync_max_age_ms"].as_duration_ns(kNsPerMs);
  return p;
}

namespace {

control::InverseCurve read_curve(const YamlField& f, control::InverseCurve fallback) {
  using control::InverseCurve;
  if (!f.present()) return fallback;
  const std::string name = f.as_string();
  const std::pair<const char*, InverseCurve> known[] = {
      {"iec_standard_inverse", InverseCurve::iec_standard_inverse},
      {"iec_very_inverse", InverseCurve::iec_very_inverse},
      {"iec_extremely_inverse", InverseCurve::iec_extremely_inverse},
      {"ieee_moderately_inverse", InverseCurve::ieee_moderately_inverse},
      {"ieee_very_inverse", InverseCurve::ieee_very_inverse},
      {"ieee_extremely_inverse", InverseCurve::ieee_extremely_inverse}};
  for (const auto& [n, c] : known)
    if (name == n) return c;
  f.fail("'" + name + "' is not a curve: iec_standard_inverse, iec_very_inverse, iec_extremely_inverse, "
         "ieee_moderately_inverse, ieee_very_inverse or ieee_extremely_inverse");
}

}  // namespace

// relays.paper.overcurrent (docs/protection.md): the defaults are kDefault* in paper_params.h.
control::OvercurrentParams paper_relay_protection(const Scenario& s) {
  control::OvercurrentParams p;
  p.pickup_a = kDefaultPickupA;
  p.time_dial = kDefaultTimeDial;
  p.definite_pickup_a = kDefaultDefinitePickupA;
  p.definite_delay_ns = kDefaultDefiniteDelayNs;
  if (!s.relays_paper || !(*s.relays_paper)["overcurrent"].present()) return p;
  const YamlField f = (*s.relays_paper)["overcurrent"];
  f.allow_keys({"pickup_a", "curve", "time_dial", "definite_pickup_a", "definite_delay_ms"});
  if (f["pickup_a"].present()) p.pickup_a = f["pickup_a"].as_double_in(0.0, 1.0e6);
  p.curve = read_curve(f["curve"], p.curve);
  if (f["time_dial"].present()) p.time_dial = f["time_dial"].as_double_in(0.01, 100.0);
  if (f["definite_pickup_a"].present()) {
    const double a = f["definite_pickup_a"].as_double_in(0.0, 1.0e6);
    p.definite_pickup_a = a > 0.0 ? std::optional<double>(a) : std::nullopt;
  }
  if (f["definite_delay_ms"].present()) p.definite_delay_ns = f["definite_delay_ms"].as_duration_ns(kNsPerMs);
  return p;
}

}  // namespace nmg::models
