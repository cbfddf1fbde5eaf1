#pragma once
// The transport-free part of an IBR agent process: it files incoming
// neighbour samples through the link model, says when tick k may be handled
// (every sample due by k from every live neighbour is in), and runs the logic.
// The DDS node and the in-process runner both drive exactly this code.
#include <memory>
#include <optional>
#include <vector>

#include "nmg/control/consensus_attack.h"
#include "nmg/core/periodic_schedule.h"
#include "nmg/core/tick_versions.h"
#include "nmg/scenario/wiring.h"
#include "nmg/sim/agent_model.h"
#include "nmg/sim/peer_inbox_set.h"

namespace nmg::sim {

struct AgentPublish {
  CommandData command;
  std::optional<ConsensusData> consensus;  // set on T_com ticks
  SyncData sync;
};

class AgentCore {
 public:
  // `events` hears the logic's milestones and every change of the two sync flags.
  AgentCore(const Scenario& s, const Wiring& w, const LinkModel& link, std::uint16_t ibr_id,
            std::unique_ptr<AgentModel> logic, EventSink events = {});

  std::uint16_t id() const { return id_; }
  const std::vector<std::uint16_t>& consensus_sources() const { return consensus_ids_; }
  const std::vector<std::uint16_t>& sync_sources() const { return sync_ids_; }

  // version: the send tick's live-set version the sender computed it at.
  void on_consensus(Tick send_tick, const ConsensusData& c, std::uint32_t version = 0);
  void on_sync(Tick send_tick, const SyncData& s, std::uint32_t version = 0);

  // Every sample the link model makes due by clock.tick from every live source is in.
  bool ready(const ClockData& clock) const;
  // The live sources whose samples due by clock.tick are not all in.
  IdMask missing_senders(const ClockData& clock) const;
  AgentPublish handle(const ClockData& clock, const MeasurementData& m);

  const AgentModel& logic() const { return *logic_; }

  // Redoing a reopened tick (docs/protocol.md, "Reopened ticks"): save()
  // before handle() keeps the state the tick starts from; restore() goes back
  // to it, with every sample received since; settle() says the handled tick
  // is final. Nothing is allocated once the copies are sized.
  void save();
  void restore();
  void settle() { saved_.open = false; }

 private:
  void report(Tick tick, const AgentTickOutput& out);
  // A staged attack on this agent (docs/attacks.md) changes the sample it sends.
  void falsify(Tick tick, ConsensusData& sample);

  std::uint16_t id_;
  ControlClock clock_;
  PeriodicSchedule consensus_schedule_;
  std::vector<std::uint16_t> consensus_ids_, sync_ids_;
  PeerInboxSet<ConsensusData> consensus_in_;
  PeerInboxSet<SyncData> sync_in_;
  AgentTickInput input_;  // reused every tick
  std::unique_ptr<AgentModel> logic_;
  EventSink events_;
  std::vector<control::ConsensusAttack> attacks_;  // the scenario's falsify faults of this agent
  Tick last_consensus_tick_ = -1;  // of the previous consensus sample: an attack's start and end are events
  SyncData last_sync_;  // flags of the previous tick: both start low
  Tick last_handled_ = -1;
  TickVersions versions_;  // of the ticks handled: their final versions (not saved: they only grow)
  struct Saved {
    PeerInboxSet<ConsensusData> consensus_in;
    PeerInboxSet<SyncData> sync_in;
    SyncData last_sync;
    Tick last_handled = -1;
    Tick last_consensus_tick = -1;
    std::unique_ptr<AgentModel> logic;
    bool open = false;  // the inboxes file every sample here too
  };
  Saved saved_;
};

}  // namespace nmg::sim
