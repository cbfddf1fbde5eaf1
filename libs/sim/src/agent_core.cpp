#include "nmg/sim/agent_core.h"

#include <algorithm>

namespace nmg::sim {

namespace {

template <class T>
bool complete(const std::vector<PeerInbox<T>>& boxes, const ClockData& clock) {
  return std::all_of(boxes.begin(), boxes.end(), [&](const PeerInbox<T>& b) {
    return !mask_has(clock.live_agents, b.sender().id) || b.complete_for(clock.tick);
  });
}

template <class T>
void file(std::vector<PeerInbox<T>>& boxes, std::uint16_t sender, Tick send_tick, const T& value) {
  for (auto& b : boxes) {
    if (b.sender().id == sender) b.receive(send_tick, value);
  }
}

}  // namespace

AgentCore::AgentCore(const Scenario& s, const Wiring& w, const LinkModel& link, std::uint16_t ibr_id,
                     std::unique_ptr<AgentLogic> logic)
    : id_(ibr_id),
      consensus_schedule_(s.clock(), s.communication.t_com_ns),
      consensus_ids_(w.comm_neighbours(ibr_id)),
      sync_ids_(w.physical_neighbours(ibr_id)),
      logic_(std::move(logic)) {
  const ProcessId me{Role::Agent, id_};
  const PeriodicSchedule every_tick(s.clock(), s.time.control_period_ns);
  for (auto j : consensus_ids_) {
    consensus_in_.emplace_back(ProcessId{Role::Agent, j}, me, Stream::Consensus, consensus_schedule_, link);
  }
  for (auto j : sync_ids_) sync_in_.emplace_back(ProcessId{Role::Agent, j}, me, Stream::Sync, every_tick, link);
}

void AgentCore::on_consensus(Tick send_tick, const ConsensusData& c) { file(consensus_in_, c.ibr_id, send_tick, c); }

void AgentCore::on_sync(Tick send_tick, const SyncData& s) { file(sync_in_, s.ibr_id, send_tick, s); }

bool AgentCore::ready(const ClockData& clock) const {
  return complete(consensus_in_, clock) && complete(sync_in_, clock);
}

template <class T>
std::vector<NeighbourView<T>> AgentCore::release(std::vector<PeerInbox<T>>& boxes, const ClockData& clock) {
  std::vector<NeighbourView<T>> views;
  views.reserve(boxes.size());
  for (auto& b : boxes) {
    const bool live = mask_has(clock.live_agents, b.sender().id);
    // A dropped neighbour's data is never used again, whatever is in flight.
    if (live) b.release(clock.tick);
    else b.clear();
    views.push_back(NeighbourView<T>{b.sender().id, live, b.latest()});
  }
  return views;
}

AgentPublish AgentCore::handle(const ClockData& clock, const MeasurementData& m) {
  AgentTickInput in;
  in.clock = clock;
  in.measurement = m;
  in.consensus = release(consensus_in_, clock);
  in.sync = release(sync_in_, clock);
  const AgentTickOutput out = logic_->step(in);
  AgentPublish pub{out.command, std::nullopt, out.sync};
  pub.command.ibr_id = id_;
  pub.sync.ibr_id = id_;
  if (consensus_schedule_.fires_at(clock.tick)) {
    pub.consensus = out.consensus;
    pub.consensus->ibr_id = id_;
  }
  return pub;
}

}  // namespace nmg::sim
