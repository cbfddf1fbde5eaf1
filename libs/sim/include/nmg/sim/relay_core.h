#pragma once
// The transport-free part of a breaker relay process (see AgentCore).
#include <memory>
#include <vector>

#include "nmg/core/tick_versions.h"
#include "nmg/scenario/wiring.h"
#include "nmg/sim/event_sink.h"
#include "nmg/sim/peer_inbox_set.h"
#include "nmg/sim/relay_model.h"

namespace nmg::sim {

class RelayCore {
 public:
  // `events` hears every change of the close decision.
  RelayCore(const Scenario& s, const Wiring& w, const LinkModel& link, std::uint16_t breaker_id,
            std::unique_ptr<RelayModel> logic, EventSink events = {});

  std::uint16_t id() const { return id_; }
  const std::vector<std::uint16_t>& sources() const { return source_ids_; }

  void on_sync(Tick send_tick, const SyncData& s, std::uint32_t version = 0);
  bool ready(const ClockData& clock) const;
  // The live IBRs whose sync samples due by clock.tick are not all in.
  IdMask missing_senders(const ClockData& clock) const;
  // The close decision for this tick, and whether its open is a trip.
  BreakerDecision handle(const ClockData& clock);

  const RelayModel& logic() const { return *logic_; }

  // Redoing a reopened tick, as AgentCore's.
  void save();
  void restore();
  void settle() { saved_.open = false; }

 private:
  std::uint16_t id_;
  std::vector<std::uint16_t> source_ids_;
  PeerInboxSet<SyncData> sync_in_;
  RelayTickInput input_;  // reused every tick
  std::unique_ptr<RelayModel> logic_;
  EventSink events_;
  bool last_close_ = false;
  bool last_trip_ = false;
  TickVersions versions_;  // of the ticks handled
  struct Saved {
    PeerInboxSet<SyncData> sync_in;
    std::unique_ptr<RelayModel> logic;
    bool last_close = false, last_trip = false;
    bool open = false;
  };
  Saved saved_;
};

}  // namespace nmg::sim
