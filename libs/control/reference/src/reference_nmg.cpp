#include "nmg/control/reference/reference_nmg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nmg/control/angle.h"
#include "nmg/control/sync_check_stage2_fig3.h"

namespace nmg::control::reference {

namespace {

// True when the schedule of period T fires at tick k: the first tick at or
// after each multiple of T (integer arithmetic, as in nmg::PeriodicSchedule).
bool periodic_fires(std::int64_t tick, Nanoseconds control_period_ns, Nanoseconds period_ns) {
  if (tick == 0) return true;
  return (tick * control_period_ns) / period_ns > ((tick - 1) * control_period_ns) / period_ns;
}

std::vector<MgId> neighbours_of(MgId id, const std::vector<std::pair<MgId, MgId>>& links) {
  std::vector<MgId> out;
  for (const auto& [a, b] : links) {
    if (a == id) out.push_back(b);
    if (b == id) out.push_back(a);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::pair<MgId, MgId>> physical_links(const std::vector<BreakerLink>& breakers) {
  std::vector<std::pair<MgId, MgId>> out;
  for (const BreakerLink& b : breakers) out.emplace_back(b.side_a, b.side_b);
  return out;
}

}  // namespace

ReferenceNmg::ReferenceNmg(ReferenceNmgSpec spec)
    : spec_(std::move(spec)),
      period_ns_(spec_.ibrs.empty() ? paper::kControlPeriodNs : spec_.ibrs.front().control_period_ns),
      network_(spec_.network),
      clusters_(spec_.ibrs.size(), spec_.breakers),
      latches_(spec_.breakers.size()) {
  const std::size_t n = spec_.ibrs.size();
  if (n != network_.inverter_count()) throw std::invalid_argument("ReferenceNmg: one IBR per inverter");
  for (std::size_t k = 0; k < n; ++k) {
    if (spec_.ibrs[k].id != k + 1 || spec_.ibrs[k].control_period_ns != period_ns_) {
      throw std::invalid_argument("ReferenceNmg: IBR ids 1..N with one control period");
    }
  }
  for (std::size_t b = 0; b < latches_.size(); ++b) {
    latches_[b].close = (spec_.breakers_initially_closed >> b & 1u) != 0;
  }
  const auto links = physical_links(spec_.breakers);
  const auto count = static_cast<Eigen::Index>(n);
  source_v_.resize(count);
  source_delta_ = Eigen::VectorXd::Zero(count);
  for (std::size_t k = 0; k < n; ++k) {
    const IbrControllerParams& p = spec_.ibrs[k];
    IbrControllerState initial;
    if (!spec_.initial_delta_rad.empty()) initial.phase.delta_rad = spec_.initial_delta_rad.at(k);
    Agent agent{IbrController(p, n, initial),
                neighbours_of(p.id, spec_.communication_links),
                neighbours_of(p.id, links), {}, {}, {}, false, false};
    agent.consensus_inputs.resize(agent.communication_neighbours.size());
    agent.adjacent_inputs.resize(agent.adjacent_mgs.size());
    agents_.push_back(std::move(agent));
    source_v_(static_cast<Eigen::Index>(k)) = soft_start(p.soft_start, 0).v_star_v;
    source_delta_(static_cast<Eigen::Index>(k)) = initial.phase.delta_rad;
  }
  if (spec_.preload_setpoint_ledgers) {
    for (Agent& agent : agents_) {
      for (const IbrControllerParams& p : spec_.ibrs) agent.controller.ledger().record(p.id, p.islanded);
    }
  }
  consensus_board_.resize(n);
  consensus_outbox_.resize(n);
  sync_board_.resize(n);
  sync_outbox_.resize(n);
  applied_breakers_ = pending_breakers_ = spec_.breakers_initially_closed;
  network_.set_breakers(applied_breakers_);
  clusters_.update(applied_breakers_);
  snapshot_.ibrs.resize(n);
}

void ReferenceNmg::apply_plant(std::int64_t tick) {
  if (pending_breakers_ != applied_breakers_) {
    applied_breakers_ = pending_breakers_;
    network_.set_breakers(applied_breakers_);
    clusters_.update(applied_breakers_);
  }
  const double h_s = to_seconds(period_ns_);
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    const Agent& agent = agents_[k];
    if (!agent.has_command) continue;
    const auto i = static_cast<Eigen::Index>(k);
    const IbrControllerOutputs& cmd = agent.last_outputs;
    source_v_(i) = cmd.v_ref_v;
    // A held command keeps ramping delta at its frequency (a lost agent's too).
    const double ramp_from = agent.lost ? source_delta_(i) : cmd.delta_ref_rad;
    source_delta_(i) = wrap_to_pi(ramp_from + h_s * (cmd.omega_ref_rad_s - spec_.ibrs[k].droop.omega_star_rad_s));
  }
  network_.solve(source_v_, source_delta_, flows_);
  if (tick == 0) {
    p_filtered_ = flows_.p_w;
    q_filtered_ = flows_.q_var;
    theta_previous_ = flows_.pcc_theta_rad;
  }
  const double blend = spec_.measurement_filter_rad_s > 0.0
                           ? -std::expm1(-spec_.measurement_filter_rad_s * h_s)
                           : 1.0;
  p_filtered_ += blend * (flows_.p_w - p_filtered_);
  q_filtered_ += blend * (flows_.q_var - q_filtered_);
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    const auto i = static_cast<Eigen::Index>(k);
    MeasurementData& m = snapshot_.ibrs[k].measured;
    m.p_w = p_filtered_(i);
    m.q_var = q_filtered_(i);
    m.v_peak_v = flows_.pcc_v(i);
    m.theta_rad = flows_.pcc_theta_rad(i);
    m.omega_rad_s = spec_.ibrs[k].droop.omega_star_rad_s +
                    phase_difference(m.theta_rad, theta_previous_(i)) / h_s;
  }
  theta_previous_ = flows_.pcc_theta_rad;
}

SampleAge ReferenceNmg::consensus_age(MgId sender, std::int64_t tick) const {
  const Published& p = consensus_board_[sender - 1u];
  return SampleAge{p.received, agents_[sender - 1u].lost, (tick - p.tick) * period_ns_};
}

void ReferenceNmg::step_agents(std::int64_t tick) {
  const Nanoseconds time_ns = tick * period_ns_;
  const bool consensus_due = periodic_fires(tick, period_ns_, spec_.consensus_period_ns);
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    Agent& agent = agents_[k];
    snapshot_.ibrs[k].lost = agent.lost;
    if (agent.lost) continue;
    for (std::size_t j = 0; j < agent.communication_neighbours.size(); ++j) {
      const MgId id = agent.communication_neighbours[j];
      agent.consensus_inputs[j] = {id, consensus_age(id, tick), consensus_board_[id - 1u].consensus};
    }
    for (std::size_t j = 0; j < agent.adjacent_mgs.size(); ++j) {
      const MgId id = agent.adjacent_mgs[j];
      const SyncPublished& s = sync_board_[id - 1u];
      agent.adjacent_inputs[j] = {id, SampleAge{s.received, agents_[id - 1u].lost, period_ns_}, s.sync};
    }
    // The reference network has no tie voltages: nothing for tie matching to act on.
    const IbrControllerInputs in{time_ns, snapshot_.ibrs[k].measured, agent.consensus_inputs,
                                 agent.adjacent_inputs, {}};
    agent.last_outputs = agent.controller.step(in, clusters_);
    agent.has_command = true;
    if (consensus_due) consensus_outbox_[k] = {true, tick, agent.last_outputs.consensus};
    const MeasurementData& m = snapshot_.ibrs[k].measured;
    sync_outbox_[k] = {true, SyncData{.ibr_id = static_cast<MgId>(k + 1),
                                      .sync_local = agent.last_outputs.sync_local,
                                      .sync = agent.last_outputs.sync,
                                      .theta_rad = m.theta_rad,
                                      .omega_rad_s = m.omega_rad_s}};
    snapshot_.ibrs[k].outputs = agent.last_outputs;
    snapshot_.ibrs[k].state = agent.controller.state();
  }
}

void ReferenceNmg::step_relays() {
  if (!spec_.relays_enabled) return;
  std::uint64_t mask = pending_breakers_;
  for (std::size_t b = 0; b < spec_.breakers.size(); ++b) {
    const BreakerLink& link = spec_.breakers[b];
    RelaySideSync sides[2];
    const MgId ids[2] = {link.side_a, link.side_b};
    for (std::size_t s = 0; s < 2; ++s) {
      const SyncPublished& flags = sync_board_[ids[s] - 1u];
      sides[s] = {ids[s], flags.sync.sync, SampleAge{flags.received, agents_[ids[s] - 1u].lost, period_ns_}};
    }
    const RelayLogicOutputs out = relay_logic_step(spec_.relay, latches_[b], RelayLogicInputs{sides, false});
    latches_[b] = out.latch;
    const std::uint64_t bit = std::uint64_t{1} << b;
    mask = out.close_command ? (mask | bit) : (mask & ~bit);
  }
  pending_breakers_ = mask;
}

void ReferenceNmg::step() {
  const std::int64_t tick = snapshot_.tick + 1;
  apply_plant(tick);
  step_agents(tick);
  step_relays();
  // Publications of this tick become visible at the next one.
  for (std::size_t k = 0; k < agents_.size(); ++k) {
    if (consensus_outbox_[k].received) consensus_board_[k] = consensus_outbox_[k];
    consensus_outbox_[k].received = false;
    if (!agents_[k].lost) sync_board_[k] = sync_outbox_[k];
  }
  snapshot_.tick = tick;
  snapshot_.time_ns = tick * period_ns_;
  snapshot_.breakers_closed = applied_breakers_;
}

void ReferenceNmg::run_until(Nanoseconds t_ns) {
  while ((snapshot_.tick + 1) * period_ns_ <= t_ns) step();
}

}  // namespace nmg::control::reference
