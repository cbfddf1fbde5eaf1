#include "nmg/sim/relay_core.h"

#include <algorithm>

namespace nmg::sim {

RelayCore::RelayCore(const Scenario& s, const Wiring& w, const LinkModel& link, std::uint16_t breaker_id,
                     std::unique_ptr<RelayLogic> logic)
    : id_(breaker_id), source_ids_(w.relay_inputs(breaker_id)), logic_(std::move(logic)) {
  const PeriodicSchedule every_tick(s.clock(), s.time.control_period_ns);
  for (auto j : source_ids_) {
    sync_in_.emplace_back(ProcessId{Role::Agent, j}, ProcessId{Role::Relay, id_}, Stream::Sync, every_tick, link);
  }
}

void RelayCore::on_sync(Tick send_tick, const SyncData& s) {
  for (auto& b : sync_in_) {
    if (b.sender().id == s.ibr_id) b.receive(send_tick, s);
  }
}

bool RelayCore::ready(const ClockData& clock) const {
  return std::all_of(sync_in_.begin(), sync_in_.end(), [&](const PeerInbox<SyncData>& b) {
    return !mask_has(clock.live_agents, b.sender().id) || b.complete_for(clock.tick);
  });
}

bool RelayCore::handle(const ClockData& clock) {
  RelayTickInput in;
  in.clock = clock;
  in.breaker_id = id_;
  for (auto& b : sync_in_) {
    const bool live = mask_has(clock.live_agents, b.sender().id);
    if (live) b.release(clock.tick);
    else b.clear();
    in.sides.push_back(NeighbourView<SyncData>{b.sender().id, live, b.latest()});
  }
  return logic_->step(in);
}

}  // namespace nmg::sim
