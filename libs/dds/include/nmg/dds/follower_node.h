#pragma once
// The part an agent and a relay process share: they follow the plant's clock
// tick by tick. Start-up handshake, the tick loop, and every way a follower
// leaves: the run finished, a stop command or signal, the plant lost, or no
// progress for the stall timeout. Out of the run at a tick, it acts on the
// fault schedule (a scheduled kill crashes it, a scheduled pause stops it
// until the launcher resumes it) or, dropped otherwise, asks to rejoin; it
// skips the ticks it is out and its core resumes safely when it is back.
#include <chrono>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "nmg/dds/liveness.h"
#include "nmg/dds/node_runtime.h"
#include "nmg/sim/event_log.h"
#include "nmg/sim/event_sink.h"
#include "nmg/sim/sample_data.h"

namespace nmg::dds {

class FollowerNode {
 public:
  FollowerNode(const NodeArgs& args, const Scenario& s, ProcessId self);
  virtual ~FollowerNode() = default;

  // Exit code: 0 finished or stopped by the launcher, 1 otherwise.
  int run();

 protected:
  // Every endpoint of the subclass has matched its peers.
  virtual bool endpoints_ready() const = 0;
  // Which endpoints have not matched, for the start-up failure event.
  virtual std::string unmatched_endpoints() const = 0;
  // Takes every waiting input sample into the core.
  virtual void drain_inputs() = 0;
  // Handles tick `clock.tick` if all its inputs are in; false to wait.
  virtual bool try_handle(const sim::ClockData& clock) = 0;
  virtual void finish() {}

  // Inputs that start a tick (clock, own measurement) wake the follower;
  // neighbour samples, which normally arrive before the next clock, wake it
  // only while a tick is waiting for them. Fewer wake-ups per tick on 2 cores.
  void attach_tick_input(fdds::Condition* c);
  void attach_neighbour_input(fdds::Condition* c);
  // The core's events go to this process's event log.
  sim::EventSink event_sink() {
    return [this](Tick k, const std::string& kind, const std::string& detail) { events_.log(k, kind, detail); };
  }

  const Scenario& scenario_;
  ProcessId self_;
  DdsContext ctx_;
  sim::EventLog events_;

 private:
  bool in_run(const sim::ClockData& c) const;
  // A clock that leaves this process out: acts on it, then the tick is skipped.
  void out_of_run(const sim::ClockData& c);

  Waiter tick_waiter_;  // tick inputs only
  Waiter any_waiter_;   // tick and neighbour inputs
  HeartbeatPublisher heartbeat_;
  StatusWriter status_;
  RunControlReader control_;
  LivenessWatch plant_watch_;
  Reader<msg::Clock> clock_reader_;
  std::map<Tick, sim::ClockData> clocks_;
  Tick next_tick_ = 0;
  bool restarted_ = false;          // joins at the first clock seen
  bool announced_drop_ = false;     // the current absence is logged and a rejoin asked
  std::chrono::steady_clock::time_point last_rejoin_request_{};
  std::chrono::steady_clock::time_point last_clock_{};
  std::optional<std::chrono::steady_clock::time_point> plant_lost_since_;
};

}  // namespace nmg::dds
