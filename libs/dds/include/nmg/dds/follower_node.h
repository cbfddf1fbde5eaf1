#pragma once
// The part an agent and a relay process share: they follow the plant's clock
// tick by tick. Start-up handshake, the tick loop, and every way a follower
// leaves: the run finished, a stop command or signal, the plant lost, or no
// progress for the stall timeout. Out of the run at a tick, it acts on the
// fault schedule (a scheduled kill crashes it, a scheduled pause stops it
// until the launcher resumes it) or, dropped otherwise, asks to rejoin; it
// skips the ticks it is out and its core resumes safely when it is back.
//
// Ticks are handled in the DDS receive thread, as the last input of a tick
// arrives (a CoalescingRunner step per sample): a hand-over to the main thread
// cost a wake-up per tick per process, on 2 cores the largest share of the
// exchange. The main thread only keeps house every kHousekeepingPeriod (stop
// commands and signals, the plant's liveliness, the stall timeout) and steps
// once more then, in case a sample came while it held the lock.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

#include "nmg/core/coalescing_runner.h"
#include "nmg/core/test_hooks.h"
#include "nmg/dds/liveness.h"
#include "nmg/dds/node_runtime.h"
#include "nmg/recording/event_log.h"
#include "nmg/sim/event_sink.h"
#include "nmg/sim/sample_data.h"

namespace nmg::dds {

class FollowerNode {
 public:
  // Where the clock comes from: the clock topic (relays), or the subclass's
  // own tick input (an agent's measurement carries it), which drain_inputs()
  // hands to clock_arrived().
  enum class ClockSource { ClockTopic, OwnInput };
  FollowerNode(const NodeArgs& args, const Scenario& s, ProcessId self, ClockSource clocks);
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
  // A clock from the subclass's own input (ClockSource::OwnInput).
  void clock_arrived(const sim::ClockData& c);
  // The first tick not yet handled or skipped: inputs for earlier ticks are done with.
  Tick next_tick() const { return next_tick_; }
  // Handles tick `clock.tick` if all its inputs are in; false to wait. The
  // tick is not final yet: the plant may reopen it (docs/protocol.md,
  // "Reopened ticks"), so the subclass keeps what it needs to undo it.
  virtual bool try_handle(const sim::ClockData& clock) = 0;
  // The tick handled last is final (a clock of a later tick came, or the
  // process leaves): its output rows may be written.
  virtual void tick_settled(Tick k) = 0;
  // The plant reopened tick k, handled last and not settled: back to the
  // state before handling it, with every sample received since.
  virtual void undo_tick(Tick k) = 0;
  // After try_handle said wait: the agents whose samples due by clock.tick are
  // not all in (reported in the heartbeats: a stall is blamed on them).
  virtual IdMask missing_senders(const sim::ClockData& clock) const = 0;
  virtual void finish() {}

  // A reader of a per-tick input (clock, measurement, neighbour samples),
  // written by `owner` alone (docs/protocol.md, "Who may write"): each
  // sample that arrives runs a step.
  template <class PubSubType>
  Reader<typename PubSubType::type> input_reader(const std::string& topic, ProcessId owner, int expected_writers) {
    Reader<typename PubSubType::type> r = ctx_.reader<PubSubType>(topic, QosClass::TickStream, expected_writers,
                                                                   &input_listener_, fdds::StatusMask::data_available());
    r.only_from(ctx_.owner_check(owner, topic, [this](const std::string& detail) {
      events_.log(next_tick_, "foreign_writer", detail);
    }));
    return r;
  }
  // The core's events go to this process's event log.
  sim::EventSink event_sink() {
    return [this](Tick k, const std::string& kind, const std::string& detail) { events_.log(k, kind, detail); };
  }

  const Scenario& scenario_;
  ProcessId self_;
  const TestHooks test_hooks_ = TestHooks::from_environment();  // docs/faults.md, "Test hooks"

 private:
  class PokeOnData : public fdds::DataReaderListener {
   public:
    explicit PokeOnData(FollowerNode& owner) : owner_(owner) {}
    void on_data_available(fdds::DataReader*) override {
      if (owner_.active_.load()) owner_.runner_.poke();
    }

   private:
    FollowerNode& owner_;
  };
  // Before ctx_: they must outlive the readers that call back into them.
  std::atomic<bool> active_{false};  // between the ready handshake and the exit; changed under the runner's lock
  CoalescingRunner runner_;
  PokeOnData input_listener_;

 protected:
  DdsContext ctx_;
  recording::EventLog events_;

 private:
  bool in_run(const sim::ClockData& c) const;
  // A clock that leaves this process out: acts on it, then the tick is skipped.
  void out_of_run(const sim::ClockData& c);
  // Under the runner's lock. Takes every input and handles every tick it can.
  void step();
  // The test hook `hang`: never returns (the launcher's SIGTERM and the 2 s alarm end the process).
  [[noreturn]] void hang(Tick k);
  // Under the runner's lock, in the main thread: stop, plant lost, stall.
  void keep_house();
  // Under the runner's lock: logs why, then end_run(code).
  void leave(int code, const std::string& kind, const std::string& detail);
  // Under the runner's lock: flushes, and ends run() with this code.
  void end_run(int code);
  // The tick handled last is final: tick_settled().
  void settle();
  // A newer version of the tick handled last: undo it and handle it again.
  void redo(const sim::ClockData& c);

  std::condition_variable leave_signal_;  // wakes run() when a step left
  std::optional<int> exit_code_;
  HeartbeatPublisher heartbeat_;
  StatusWriter status_;
  RunControlReader control_;
  LivenessWatch plant_watch_;
  std::optional<Reader<msg::Clock>> clock_reader_;  // ClockSource::ClockTopic only
  bool aborted_ = false;                            // a clock of this step said the run is aborted
  std::map<Tick, sim::ClockData> clocks_;
  Tick next_tick_ = 0;
  // The tick handled last and the clock version it was handled at; until it
  // is settled a newer version of its clock (reopened_) makes it be redone.
  struct Handled {
    Tick tick = -1;
    std::uint32_t version = 0;
  };
  Handled handled_;
  bool unsettled_ = false;
  std::optional<sim::ClockData> reopened_;
  std::chrono::steady_clock::time_point last_progress_{};
  bool restarted_ = false;          // joins at the first clock seen
  bool announced_drop_ = false;     // the current absence is logged and a rejoin asked
  std::chrono::steady_clock::time_point last_rejoin_request_{};
  std::chrono::steady_clock::time_point last_clock_{};
  std::optional<std::chrono::steady_clock::time_point> plant_lost_since_;
};

}  // namespace nmg::dds
