#include "nmg/control/ibr_controller.h"

#include "nmg/control/angle.h"
#include "nmg/control/sync_check_stage2_fig3.h"

namespace nmg::control {

namespace {
constexpr std::size_t kExpectedMaxNeighbours = 16;
}

IbrController::IbrController(IbrControllerParams params, std::size_t mg_count,
                             IbrControllerState initial)
    : params_(params), state_(initial), ledger_(mg_count) {
  ledger_.record(params_.id, params_.islanded);
  omega_terms_.reserve(kExpectedMaxNeighbours);
  q_ratio_terms_.reserve(kExpectedMaxNeighbours);
  theta_terms_.reserve(kExpectedMaxNeighbours);
  theta_now_terms_.reserve(kExpectedMaxNeighbours);
  adjacent_flags_.reserve(kExpectedMaxNeighbours);
}

void IbrController::learn_setpoints(std::span<const NeighbourConsensus> consensus) {
  // Islanded setpoints are static per MG: any received sample is good evidence.
  for (const NeighbourConsensus& n : consensus) {
    if (!n.age.received || n.age.lost) continue;
    ledger_.record(n.ibr_id, IslandedSetpoint{n.last.p_star_islanded_w, n.last.q_star_islanded_var,
                                              n.last.s_rated_va});
  }
}

void IbrController::build_neighbour_terms(const IbrControllerInputs& in,
                                          const ClusterMap& clusters, bool soft_start_active) {
  const std::size_t count = in.consensus.size();
  omega_terms_.resize(count);
  q_ratio_terms_.resize(count);
  theta_terms_.resize(count);
  theta_now_terms_.resize(count);
  for (std::size_t j = 0; j < count; ++j) {
    const NeighbourConsensus& n = in.consensus[j];
    const Freshness freshness = classify_sample(n.age, params_.consensus_max_age_ns);
    const ConsensusGains gains =
        consensus_gains(true, clusters.connected(params_.id, n.ibr_id), soft_start_active);
    omega_terms_[j] = {n.last.omega_secondary_rad_s, gains.a, freshness};
    q_ratio_terms_[j] = {n.last.q_ratio, gains.b, freshness};
    // Eq. (8) takes theta_j as sent, every T_com (the paper's consensus); the
    // Fig. 2 check takes its current value (current_angle). Not both: in eq.
    // (8) an extrapolated angle counts the neighbour's own consensus
    // correction a second time and the loop overshoots (docs/control.md).
    theta_terms_[j] = {n.last.theta_rad, gains.d, freshness};
    theta_now_terms_[j] = {current_angle(n, in.adjacent), gains.d, freshness};
  }
}

// A neighbour's PCC angle now, for the Fig. 2 phase term: from its per-tick
// sync sample when it is a physically adjacent MG's and fresh (one tick old:
// 0.04 deg at 0.01 Hz), else from its consensus sample (up to 2.5 s old),
// each brought to this tick with the sender's frequency.
double IbrController::current_angle(const NeighbourConsensus& n, std::span<const AdjacentSync> adjacent) const {
  const double omega_star = params_.droop.omega_star_rad_s;
  for (const AdjacentSync& a : adjacent) {
    if (a.ibr_id != n.ibr_id || classify_sample(a.age, params_.sync_flag_max_age_ns) != Freshness::fresh) continue;
    return angle_now(a.last.theta_rad, a.last.omega_rad_s, omega_star, to_seconds(a.age.age_ns));
  }
  return angle_now(n.last.theta_rad, n.last.omega_rad_s, omega_star, to_seconds(n.age.age_ns));
}

void IbrController::build_adjacent_flags(std::span<const AdjacentSync> adjacent) {
  adjacent_flags_.resize(adjacent.size());
  for (std::size_t j = 0; j < adjacent.size(); ++j) {
    adjacent_flags_[j] = {adjacent[j].last.sync_local,
                          classify_sample(adjacent[j].age, params_.sync_flag_max_age_ns)};
  }
}

ClusterShare IbrController::current_share(const ClusterMap& clusters) const {
  return params_.hand_over_setpoints
             ? cluster_share(params_.id, params_.islanded, clusters, ledger_)
             : ClusterShare{1.0, params_.islanded.p_star_w, params_.islanded.q_star_var, 1, true};
}

void IbrController::resume_from(const IbrControllerInputs& in, const ClusterMap& clusters) {
  learn_setpoints(in.consensus);
  const ClusterShare share = current_share(clusters);
  const MeasurementData& m = in.measured;
  const double v_star = soft_start(params_.soft_start, in.time_ns).v_star_v;
  state_.dapi.omega_secondary_rad_s =
      (m.omega_rad_s - params_.droop.omega_star_rad_s) + params_.droop.m_rad_s_per_w * (m.p_w - share.p_star_w);
  state_.dapi.e_v = (m.v_peak_v - v_star) + params_.droop.n_v_per_var * (m.q_var - share.q_star_var);
  state_.phase.delta_rad = m.theta_rad;
  state_.sync_dwell = DwellState{};
  state_.tie_trim_fraction = 0.0;
  state_.tie_unbalance_ref = {};
}

IbrControllerOutputs IbrController::step(const IbrControllerInputs& in,
                                         const ClusterMap& clusters) {
  IbrControllerOutputs out;
  const double h_s = to_seconds(params_.control_period_ns);
  const MeasurementData& meas = in.measured;

  const SoftStartOutputs ramp = soft_start(params_.soft_start, in.time_ns);
  out.soft_start_active = ramp.ramping;

  learn_setpoints(in.consensus);
  out.share = current_share(clusters);
  // The matched V* (tie_voltage_matching.h): nominal plus this IBR's trim.
  const double v_trim_v = state_.tie_trim_fraction * params_.soft_start.v_nominal_v;

  out.droop = droop_step(params_.droop, DroopInputs{meas.p_w, meas.q_var, out.share.p_star_w,
                                                    out.share.q_star_var, ramp.v_star_v + v_trim_v,
                                                    state_.dapi.omega_secondary_rad_s,
                                                    state_.dapi.e_v});

  build_neighbour_terms(in, clusters, ramp.ramping);
  build_adjacent_flags(in.adjacent);

  const PhaseConsensusInputs phase_in{out.droop.omega_error_rad_s, meas.theta_rad, theta_terms_};
  out.omega_ref_rad_s = params_.droop.omega_star_rad_s + phase_rate_rad_s(params_.phase, phase_in);
  out.v_ref_v = out.droop.v_v;
  out.delta_ref_rad = state_.phase.delta_rad;
  out.unbalance_ref = state_.tie_unbalance_ref;

  out.local_check = sync_check_local(
      params_.sync_local, state_.sync_dwell,
      SyncCheckLocalInputs{meas.omega_rad_s, params_.droop.omega_star_rad_s, meas.v_peak_v,
                           params_.soft_start.v_nominal_v, v_trim_v, meas.theta_rad, theta_now_terms_,
                           !ramp.ramping, params_.control_period_ns});
  out.sync_local = out.local_check.sync_local;
  out.sync = sync_check_stage2(SyncStage2Inputs{out.sync_local, adjacent_flags_});

  const double q_ratio = meas.q_var / params_.q_ratio_base_var;
  out.consensus = ConsensusData{.ibr_id = params_.id,
                                .omega_secondary_rad_s = state_.dapi.omega_secondary_rad_s,
                                .q_ratio = q_ratio,
                                .theta_rad = meas.theta_rad,
                                .omega_rad_s = meas.omega_rad_s,
                                .p_star_islanded_w = params_.islanded.p_star_w,
                                .q_star_islanded_var = params_.islanded.q_star_var,
                                .s_rated_va = params_.islanded.s_rated_va,
                                .relayed = {}};

  state_.dapi = dapi_step(params_.dapi, state_.dapi,
                          DapiInputs{out.droop.omega_error_rad_s, out.droop.v_error_v, q_ratio,
                                     omega_terms_, q_ratio_terms_},
                          h_s);
  state_.phase = phase_consensus_step(params_.phase, state_.phase, phase_in, h_s);
  state_.sync_dwell = out.local_check.dwell;
  state_.tie_trim_fraction =
      ramp.ramping ? 0.0 : tie_trim_step(params_.tie_matching, state_.tie_trim_fraction, in.open_ties, h_s);
  state_.tie_unbalance_ref =
      ramp.ramping ? std::complex<double>{}
                   : tie_unbalance_step(params_.tie_matching, state_.tie_unbalance_ref, in.open_ties, h_s);
  return out;
}

}  // namespace nmg::control
