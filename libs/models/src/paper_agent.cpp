#include "nmg/models/paper_agent.h"

#include <algorithm>
#include <complex>

#include "nmg/models/paper_params.h"
#include "nmg/models/sample_age.h"

namespace nmg::models {

namespace {

std::vector<control::MgId> mg_of_ibr(const Scenario& s) {
  std::vector<control::MgId> mg(kMaxIds + 1, 0);
  for (const IbrConfig& i : s.ibrs) mg[i.id] = i.mg;
  return mg;
}

// The breakers on this IBR's microgrid's boundary, with where their sides are measured.
std::vector<PaperAgent::MyTie> ties_of_mg(const Scenario& s, std::uint16_t ibr_id) {
  std::vector<PaperAgent::MyTie> out;
  for (const IbrConfig& i : s.ibrs) {
    if (i.id != ibr_id) continue;
    for (const BreakerConfig& b : s.breakers) {
      const std::size_t side_a = 2 * (b.id - 1u), side_b = side_a + 1;
      if (b.mg_a == i.mg) out.push_back({b.id, side_a, side_b});
      else if (b.mg_b == i.mg) out.push_back({b.id, side_b, side_a});
    }
  }
  return out;
}

IdMask breaker_mask(const std::vector<PaperAgent::MyTie>& ties) {
  IdMask out = 0;
  for (const PaperAgent::MyTie& t : ties) out |= id_bit(t.breaker_id);
  return out;
}

std::vector<control::BreakerLink> breaker_links(const Scenario& s) {
  std::vector<control::BreakerLink> links;
  for (const BreakerConfig& b : s.breakers) links.push_back({b.mg_a, b.mg_b});
  return links;
}

}  // namespace

PaperAgent::PaperAgent(const Scenario& s, std::uint16_t ibr_id)
    : clock_(s.clock()),
      mg_of_ibr_(mg_of_ibr(s)),
      breaker_ids_(s.breaker_ids()),
      my_ties_(ties_of_mg(s, ibr_id)),
      my_breakers_(breaker_mask(my_ties_)),
      clusters_(mg_count(s), breaker_links(s)),
      controller_(paper_controller_params(s, ibr_id), mg_count(s)) {
  if (paper_plausibility_guard(s)) {
    bounds_of_ibr_.resize(kMaxIds + 1);
    for (const IbrConfig& i : s.ibrs) bounds_of_ibr_[i.id] = paper_consensus_bounds(s, i.id);
  }
  // Farther MGs: preloaded from the scenario, or learnt hop by hop (relayed_setpoints()).
  if (paper_setpoint_source(s) != SetpointSource::scenario) return;
  for (const IbrConfig& i : s.ibrs) controller_.ledger().record(i.mg, paper_controller_params(s, i.id).islanded);
}

std::uint64_t PaperAgent::cluster_mask(IdMask breakers_closed) const {
  std::uint64_t mask = 0;
  for (std::size_t k = 0; k < breaker_ids_.size(); ++k) {
    if (mask_has(breakers_closed, breaker_ids_[k])) mask |= std::uint64_t{1} << k;
  }
  return mask;
}

// Every other MG's islanded setpoints this agent knows, for its neighbours:
// flooding, so the whole cluster's reach every member (T_com per hop).
std::vector<RelayedSetpointData> PaperAgent::relayed_setpoints() const {
  std::vector<RelayedSetpointData> out;
  const control::SetpointLedger& ledger = controller_.ledger();
  for (std::size_t mg = 1; mg <= ledger.mg_count(); ++mg) {
    const auto& e = ledger.find(static_cast<control::MgId>(mg));
    if (!e || mg == controller_.params().id) continue;
    out.push_back({static_cast<std::uint16_t>(mg), e->p_star_w, e->q_star_var, e->s_rated_va});
  }
  return out;
}

// Neighbour j's newest sample as this agent uses it: as received, or with the
// guard on, the newest that passed it (a refused one is an event, and the
// sender's last plausible sample ages until it is stale).
const std::optional<HeldSample<ConsensusData>>& PaperAgent::screened(std::size_t j,
                                                                    const sim::NeighbourView<ConsensusData>& view) {
  if (bounds_of_ibr_.empty()) return view.latest;
  Screened& s = screened_[j];
  if (!view.latest) {
    s = Screened{};  // forgotten with its sender
  } else if (view.latest->send_tick != s.looked_at) {
    s.looked_at = view.latest->send_tick;
    if (const auto why = control::implausible(view.latest->value, bounds_of_ibr_[view.ibr_id])) {
      refusals_.push_back({"consensus_refused", "IBR " + std::to_string(view.ibr_id) + "'s sample of tick " +
                                                    std::to_string(view.latest->send_tick) + ": " + *why});
    } else {
      s.accepted = view.latest;
    }
  }
  return s.accepted;
}

void PaperAgent::convert_inputs(const sim::AgentTickInput& in) {
  const Tick now = in.clock.tick;
  screened_.resize(in.consensus.size());
  consensus_.resize(in.consensus.size());
  for (std::size_t j = 0; j < in.consensus.size(); ++j) {
    const auto& view = in.consensus[j];
    const auto& latest = screened(j, view);
    // What neighbours relay is static per MG: any sample that got through is good evidence.
    if (view.live && latest) {
      for (const RelayedSetpointData& r : latest->value.relayed) {
        if (r.mg_id < 1 || r.mg_id > controller_.ledger().mg_count()) continue;
        controller_.ledger().record(r.mg_id, {r.p_star_islanded_w, r.q_star_islanded_var, r.s_rated_va});
      }
    }
    // The samples go to the controller as received, under the sender's MG id.
    control::NeighbourConsensus& n = consensus_[j];
    n.ibr_id = mg_of_ibr_[view.ibr_id];
    n.age = sample_age(latest, view.live, now, clock_);
    // Assigned in place, so that the relayed list reuses its storage from tick to tick.
    if (latest) {
      n.last = latest->value;
    } else {
      n.last = ConsensusData{};
    }
  }
  adjacent_.resize(in.sync.size());
  for (std::size_t j = 0; j < in.sync.size(); ++j) {
    const auto& view = in.sync[j];
    adjacent_[j] = {mg_of_ibr_[view.ibr_id], sample_age(view, now, clock_),
                    view.latest ? view.latest->value : SyncData{}};
  }
  read_open_ties(in.clock);
}

// The open breakers of this MG as the plant measured their sides (none from a
// plant without a circuit: then there is nothing to match).
void PaperAgent::read_open_ties(const sim::ClockData& clock) {
  open_ties_.clear();
  const std::vector<double>& v = clock.breaker_side_v_pu;
  const std::vector<double>& u = clock.breaker_side_unbalance;  // two values per side slot
  const auto unbalance = [&u](std::size_t slot) {
    return 2 * slot + 1 < u.size() ? std::complex<double>(u[2 * slot], u[2 * slot + 1]) : std::complex<double>{};
  };
  for (const MyTie& t : my_ties_) {
    if (mask_has(clock.breakers_closed, t.breaker_id) || std::max(t.own_slot, t.far_slot) >= v.size()) continue;
    open_ties_.push_back({v[t.own_slot], v[t.far_slot], unbalance(t.own_slot), unbalance(t.far_slot)});
  }
}

control::IbrControllerInputs PaperAgent::controller_inputs(const sim::AgentTickInput& in) const {
  return {.time_ns = clock_.time_of(in.clock.tick),
          .measured = in.measurement,
          .consensus = consensus_,
          .adjacent = adjacent_,
          .open_ties = open_ties_};
}

void PaperAgent::rejoin(const sim::AgentTickInput& in) {
  clusters_.update(cluster_mask(in.clock.breakers_closed));
  seen_reset_ = in.clock.breakers_reset;  // resume_from starts the dwell over anyway
  convert_inputs(in);  // what it refuses here, the step after reports
  controller_.resume_from(controller_inputs(in), clusters_);
  was_ramping_ = false;  // a soft start done before it left is not reported again
}

// A breaker of this MG that the plant has just opened on its own (a trip)
// needs a fresh synchronization: the Fig. 2 dwell starts over, so IBR_SYNC
// falls and can only rise again after the conditions have held anew.
void PaperAgent::follow_plant_openings(IdMask breakers_reset) {
  if ((breakers_reset & ~seen_reset_ & my_breakers_) != 0) controller_.restart_sync_check();
  seen_reset_ = breakers_reset;
}

sim::AgentTickOutput PaperAgent::step(const sim::AgentTickInput& in) {
  clusters_.update(cluster_mask(in.clock.breakers_closed));
  follow_plant_openings(in.clock.breakers_reset);
  convert_inputs(in);
  const MeasurementData& m = in.measurement;
  last_ = controller_.step(controller_inputs(in), clusters_);

  sim::AgentTickOutput out;
  out.events.swap(refusals_);
  refusals_.clear();
  out.command = {m.ibr_id, last_.omega_ref_rad_s, last_.v_ref_v, last_.delta_ref_rad, last_.unbalance_ref.real(),
                 last_.unbalance_ref.imag()};
  out.consensus = last_.consensus;
  out.consensus.ibr_id = m.ibr_id;  // the controller knows its MG, the topic is per IBR
  out.consensus.relayed = relayed_setpoints();
  out.sync = {m.ibr_id, last_.sync_local, last_.sync, m.theta_rad, m.omega_rad_s};
  if (was_ramping_ && !last_.soft_start_active) out.events.push_back({"soft_start_done", "V* at nominal"});
  was_ramping_ = last_.soft_start_active;
  return out;
}

std::vector<std::string> PaperAgent::record_columns() const {
  return {"omega_secondary_rad_s", "e_v", "delta_ref_rad", "omega_ref_rad_s", "v_ref_v",
          "p_star_w", "q_star_var", "sync_local", "sync", "soft_start_active",
          "freq_error_hz", "voltage_error_fraction", "phase_sum_rad", "tie_trim_fraction",
          "tie_unbalance_re", "tie_unbalance_im"};
}

void PaperAgent::record_values(std::vector<double>& out) const {
  // The state after this tick's step: what the next tick's references use.
  const control::IbrControllerState& st = controller_.state();
  const auto flag = [](bool b) { return b ? 1.0 : 0.0; };
  out.insert(out.end(), {st.dapi.omega_secondary_rad_s, st.dapi.e_v, last_.delta_ref_rad, last_.omega_ref_rad_s,
                         last_.v_ref_v, last_.share.p_star_w, last_.share.q_star_var, flag(last_.sync_local),
                         flag(last_.sync), flag(last_.soft_start_active), last_.local_check.frequency_error_hz,
                         last_.local_check.voltage_error_fraction, last_.local_check.phase_sum_rad,
                         st.tie_trim_fraction, st.tie_unbalance_ref.real(), st.tie_unbalance_ref.imag()});
}

}  // namespace nmg::models
