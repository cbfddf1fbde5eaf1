#include "nmg/models/paper_params.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "nmg/core/input_error.h"

namespace nmg::models {

namespace {

std::size_t ibr_index(const Scenario& s, std::uint16_t ibr_id) {
  for (std::size_t k = 0; k < s.ibrs.size(); ++k) {
    if (s.ibrs[k].id == ibr_id) return k;
  }
  throw InputError(s.source_file, "ibrs", "no IBR with id " + std::to_string(ibr_id));
}

// Q_i* of eq. (7)'s b-term (dapi.q_ratio_base): `connected_share` (default,
// the paper's Q_i/Q_i*) is the IBR's participation share of the whole NMG's
// islanded Q*, alpha_i sum_j Q*_j with alpha_i = S_i / sum_j S_j, the Q it
// carries once every MG is connected; `rated` is Q_rated = S_i (the earlier
// reading of the brief). Constant either way (see ibr_controller.h).
double q_ratio_base_var(const Scenario& s, QRatioBase base, const IbrConfig& ibr) {
  if (base == QRatioBase::rated) return ibr.rating_va;
  const double share_var = connected_share_var(s, ibr);
  if (!(share_var > 0.0)) {
    const YamlField section = s.agent_model.section("paper");
    section["dapi"]["q_ratio_base"].fail("IBR " + std::to_string(ibr.id) + "'s share of the islanded Q* of every MG is " +
                                         std::to_string(share_var) +
                                         " var: Q_i/Q_i* needs Q_i* > 0; use q_ratio_base: rated");
  }
  return share_var;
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
  if (!ibr.p_star_w || !ibr.q_star_var) {
    // Named by id: with a layout, the IBR list is the layout's, not the order the file writes.
    throw InputError(s.source_file, "ibrs", "IBR " + std::to_string(ibr_id) +
                                                " needs p_star_kw and q_star_kvar with agents.model: paper "
                                                "(the islanded setpoints: the MG's served load, paper Sec. IV)");
  }
  const PaperAgentSection section = paper_agent_section(s);
  control::IbrControllerParams p = section.controller;
  p.id = ibr.mg;
  p.islanded = {.p_star_w = *ibr.p_star_w, .q_star_var = *ibr.q_star_var, .s_rated_va = ibr.rating_va};
  p.control_period_ns = s.time.control_period_ns;
  p.q_ratio_base_var = q_ratio_base_var(s, section.q_ratio_base, ibr);
  // Unset: 2.5 T_com, one lost sample plus half a period of latency (chosen).
  p.consensus_max_age_ns = section.consensus_max_age_ns.value_or(s.communication.t_com_ns * 5 / 2);
  return p;
}

SetpointSource paper_setpoint_source(const Scenario& s) { return paper_agent_section(s).setpoints_from; }

bool paper_plausibility_guard(const Scenario& s) { return paper_agent_section(s).plausibility_guard; }

// Where each bound comes from: the frequency band is the one the plant holds
// every inverter's frequency reference to (plant.command_limits); Omega of
// eq. (6) enters that reference beside the droop term m (P - P*), which is at
// most 2 m S_rated with P and P* within the rating; |Q| <= S_rated bounds
// Q/Q*; P* and Q* are loads one IBR of that rating serves.
control::ConsensusBounds paper_consensus_bounds(const Scenario& s, std::uint16_t sender) {
  const control::IbrControllerParams p = paper_controller_params(s, sender);
  const double band = s.command_limits.max_frequency_deviation_pct / 100.0;
  return {.omega_star_rad_s = p.droop.omega_star_rad_s,
          .max_frequency_deviation = band,
          .max_abs_omega_secondary_rad_s = band * p.droop.omega_star_rad_s +
                                           2.0 * p.droop.m_rad_s_per_w * p.islanded.s_rated_va,
          .max_abs_q_ratio = p.islanded.s_rated_va / std::abs(p.q_ratio_base_var),
          .s_rated_va = p.islanded.s_rated_va};
}

sim::ClosingLimits table1_closing_limits(const Scenario& s) {
  const control::SyncCheckLocalParams c = paper_agent_section(s).controller.sync_local;
  return sim::table1_limits_across_breaker(c.max_frequency_error_hz, 100.0 * c.max_voltage_error_fraction,
                                           c.max_phase_sum_rad * 180.0 / std::numbers::pi);
}

control::RelayLogicParams paper_relay_params(const Scenario& s) { return paper_relay_section(s).logic; }

control::OvercurrentParams paper_relay_protection(const Scenario& s) { return paper_relay_section(s).overcurrent; }

}  // namespace nmg::models
