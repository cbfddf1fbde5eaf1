#include "nmg/sim/agent_core.h"

namespace nmg::sim {

AgentCore::AgentCore(const Scenario& s, const Wiring& w, const LinkModel& link, std::uint16_t ibr_id,
                     std::unique_ptr<AgentModel> logic, EventSink events)
    : id_(ibr_id),
      clock_(s.clock()),
      consensus_schedule_(s.clock(), s.communication.t_com_ns),
      consensus_ids_(w.comm_neighbours(ibr_id)),
      sync_ids_(w.physical_neighbours(ibr_id)),
      logic_(std::move(logic)),
      events_(std::move(events)) {
  const ProcessId me{Role::Agent, id_};
  const PeriodicSchedule every_tick(s.clock(), s.time.control_period_ns);
  for (auto j : consensus_ids_) {
    consensus_in_.add(PeerInbox<ConsensusData>({Role::Agent, j}, me, Stream::Consensus, consensus_schedule_, link));
  }
  for (auto j : sync_ids_) sync_in_.add(PeerInbox<SyncData>({Role::Agent, j}, me, Stream::Sync, every_tick, link));
  for (const control::ConsensusAttackParams& a : s.faults.attacks)
    if (a.ibr_id == id_) attacks_.emplace_back(a);
}

void AgentCore::on_consensus(Tick send_tick, const ConsensusData& c, std::uint32_t version) {
  consensus_in_.receive(c.ibr_id, send_tick, c, version);
  if (saved_.open) saved_.consensus_in.receive(c.ibr_id, send_tick, c, version);
}

void AgentCore::on_sync(Tick send_tick, const SyncData& s, std::uint32_t version) {
  sync_in_.receive(s.ibr_id, send_tick, s, version);
  if (saved_.open) saved_.sync_in.receive(s.ibr_id, send_tick, s, version);
}

void AgentCore::save() {
  saved_.consensus_in = consensus_in_;
  saved_.sync_in = sync_in_;
  saved_.last_sync = last_sync_;
  saved_.last_handled = last_handled_;
  saved_.last_consensus_tick = last_consensus_tick_;
  copy_model_into(saved_.logic, *logic_);
  saved_.open = true;
}

void AgentCore::restore() {
  consensus_in_ = saved_.consensus_in;
  sync_in_ = saved_.sync_in;
  last_sync_ = saved_.last_sync;
  last_handled_ = saved_.last_handled;
  last_consensus_tick_ = saved_.last_consensus_tick;
  logic_->assign_from(*saved_.logic);
  saved_.open = false;  // used up: the next save() makes a fresh one
}

// Each attack keeps the genuine sample first (a replay or freeze plays it
// back later), then the one whose window holds this tick changes it.
void AgentCore::falsify(Tick tick, ConsensusData& sample) {
  const control::Nanoseconds t = clock_.time_of(tick);
  const control::Nanoseconds before = last_consensus_tick_ < 0 ? -1 : clock_.time_of(last_consensus_tick_);
  last_consensus_tick_ = tick;
  for (control::ConsensusAttack& a : attacks_) a.observe(t, sample);
  bool any_now = false, one_ended = false;
  for (const control::ConsensusAttack& a : attacks_) {
    a.falsify(t, sample);
    const bool was = before >= 0 && a.active_at(before), is = a.active_at(t);
    any_now |= is;
    one_ended |= was && !is;
    if (events_ && is && !was) events_(tick, "attack_began", "IBR " + std::to_string(id_) + " sends " + a.describe());
  }
  // Back-to-back windows: the next attack began, the samples are not genuine again.
  if (events_ && one_ended && !any_now) {
    events_(tick, "attack_ended", "IBR " + std::to_string(id_) + " sends genuine samples again");
  }
}

void AgentCore::report(Tick tick, const AgentTickOutput& out) {
  if (!events_) return;
  for (const LogicEvent& e : out.events) events_(tick, e.kind, e.detail);
  const auto edge = [&](bool before, bool now, const char* flag) {
    if (before != now) events_(tick, std::string(flag) + (now ? "_rose" : "_fell"), "IBR " + std::to_string(id_));
  };
  edge(last_sync_.sync_local, out.sync.sync_local, "sync_local");
  edge(last_sync_.sync, out.sync.sync, "sync");
  last_sync_ = out.sync;
}

bool AgentCore::ready(const ClockData& clock) const {
  return consensus_in_.complete_for(clock.tick, clock.live_agents, versions_) &&
         sync_in_.complete_for(clock.tick, clock.live_agents, versions_);
}

IdMask AgentCore::missing_senders(const ClockData& clock) const {
  return consensus_in_.missing_senders(clock.tick, clock.live_agents, versions_) |
         sync_in_.missing_senders(clock.tick, clock.live_agents, versions_);
}

AgentPublish AgentCore::handle(const ClockData& clock, const MeasurementData& m) {
  versions_.saw(clock.tick, clock.version);
  input_.clock = clock;
  input_.measurement = m;
  consensus_in_.release(clock.tick, clock.live_agents, input_.consensus);
  sync_in_.release(clock.tick, clock.live_agents, input_.sync);
  if (clock.tick != last_handled_ + 1) {
    logic_->rejoin(input_);
    if (events_) events_(clock.tick, "rejoined", "after tick " + std::to_string(last_handled_));
  }
  last_handled_ = clock.tick;
  const AgentTickOutput out = logic_->step(input_);
  report(clock.tick, out);
  AgentPublish pub{out.command, std::nullopt, out.sync};
  pub.command.ibr_id = id_;
  pub.sync.ibr_id = id_;
  if (consensus_schedule_.fires_at(clock.tick)) {
    pub.consensus = out.consensus;
    pub.consensus->ibr_id = id_;
    if (!attacks_.empty()) falsify(clock.tick, *pub.consensus);
  }
  return pub;
}

}  // namespace nmg::sim
