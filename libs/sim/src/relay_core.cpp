#include "nmg/sim/relay_core.h"


namespace nmg::sim {

RelayCore::RelayCore(const Scenario& s, const Wiring& w, const LinkModel& link, std::uint16_t breaker_id,
                     std::unique_ptr<RelayModel> logic, EventSink events)
    : id_(breaker_id), source_ids_(w.relay_inputs(breaker_id)), logic_(std::move(logic)), events_(std::move(events)) {
  const PeriodicSchedule every_tick(s.clock(), s.time.control_period_ns);
  for (auto j : source_ids_) {
    sync_in_.add(PeerInbox<SyncData>({Role::Agent, j}, {Role::Relay, id_}, Stream::Sync, every_tick, link));
  }
  input_.breaker_id = id_;
}

void RelayCore::on_sync(Tick send_tick, const SyncData& s, std::uint32_t version) {
  sync_in_.receive(s.ibr_id, send_tick, s, version);
  if (saved_.open) saved_.sync_in.receive(s.ibr_id, send_tick, s, version);
}

bool RelayCore::ready(const ClockData& clock) const {
  return sync_in_.complete_for(clock.tick, clock.live_agents, versions_);
}

IdMask RelayCore::missing_senders(const ClockData& clock) const {
  return sync_in_.missing_senders(clock.tick, clock.live_agents, versions_);
}

void RelayCore::save() {
  saved_.sync_in = sync_in_;
  copy_model_into(saved_.logic, *logic_);
  saved_.last_close = last_close_;
  saved_.last_trip = last_trip_;
  saved_.open = true;
}

void RelayCore::restore() {
  sync_in_ = saved_.sync_in;
  logic_->assign_from(*saved_.logic);
  last_close_ = saved_.last_close;
  last_trip_ = saved_.last_trip;
  saved_.open = false;  // used up: the next save() makes a fresh one
}

BreakerDecision RelayCore::handle(const ClockData& clock) {
  versions_.saw(clock.tick, clock.version);
  input_.clock = clock;
  sync_in_.release(clock.tick, clock.live_agents, input_.sides);
  const bool close = logic_->step(input_);
  const std::string cause = logic_->trip_cause();
  const bool trip = !close && !cause.empty();
  if (events_ && trip && !last_trip_) events_(clock.tick, "protection_trip", "breaker " + std::to_string(id_) + ": " + cause);
  if (close != last_close_ && events_) {
    events_(clock.tick, close ? "close_commanded" : "open_commanded", "breaker " + std::to_string(id_));
  }
  last_close_ = close;
  last_trip_ = trip;
  return {close, trip};
}

}  // namespace nmg::sim
