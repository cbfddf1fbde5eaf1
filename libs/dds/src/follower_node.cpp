#include "nmg/dds/follower_node.h"

#include <chrono>
#include <csignal>

#include <spdlog/spdlog.h>

#include "nmg/dds/conversions.h"
#include "nmg/dds/every.h"
#include "nmg/dds/topics.h"
#include "nmg/sim/output_files.h"

namespace nmg::dds {

FollowerNode::FollowerNode(const NodeArgs& args, const Scenario& s, ProcessId self)
    : scenario_(s),
      self_(self),
      ctx_(participant_spec(args, s, self), s.dds),
      events_(sim::events_path(args.out_dir, self), to_string(self), args.run_epoch_ns, s.clock(), args.restarted),
      heartbeat_(ctx_),
      status_(ctx_),
      control_(ctx_),
      plant_watch_(ctx_, {ProcessId{Role::Plant, 0}}),
      clock_reader_(ctx_.reader<msg::ClockPubSubType>(kClockTopic, QosClass::TickStream, 1)),
      restarted_(args.restarted) {
  attach_tick_input(clock_reader_.condition());
  // Run control and heartbeats are polled (kHousekeepingPeriod), not waited
  // on: heartbeats would wake every follower for every process's heartbeat.
}

void FollowerNode::attach_tick_input(fdds::Condition* c) {
  tick_waiter_.attach(c);
  any_waiter_.attach(c);
}

void FollowerNode::attach_neighbour_input(fdds::Condition* c) { any_waiter_.attach(c); }

bool FollowerNode::in_run(const sim::ClockData& c) const {
  const IdMask live = self_.role == Role::Agent ? c.live_agents : c.live_relays;
  return mask_has(live, self_.id);
}

void FollowerNode::out_of_run(const sim::ClockData& c) {
  const FaultSchedule& f = scenario_.faults.processes;
  if (const auto kind = f.leaves_at(self_, c.tick)) {
    // What it wrote so far stays readable: complete lines up to the last tick.
    finish();
    if (*kind == ProcessFaultKind::Kill) {
      events_.log(c.tick, "killed", "scheduled kill");
      std::raise(SIGKILL);
    }
    events_.log(c.tick, "paused", "scheduled pause");
    std::raise(SIGSTOP);  // the launcher resumes it when the plant reaches the pause's end
    events_.log(c.tick, "resumed", "");
    return;
  }
  if (f.out_at(self_, c.tick)) return;  // the schedule brings it back: just wait
  // Dropped by the plant (liveliness, stall, the launcher): ask to come back,
  // about once a second, until the clock has it again.
  const auto now = std::chrono::steady_clock::now();
  if (!announced_drop_) events_.log(c.tick, "dropped", "the plant no longer counts this process in the run");
  if (!announced_drop_ || now - last_rejoin_request_ > std::chrono::seconds(1)) {
    status_.publish(msg::PROCESS_READY, "rejoin");
    last_rejoin_request_ = now;
  }
  announced_drop_ = true;
}

int FollowerNode::run() {
  if (!wait_for([&] { return clock_reader_.ready() && endpoints_ready(); }, scenario_.dds.startup_timeout_ns)) {
    events_.log(0, "startup_failed", "endpoints did not match within the startup timeout: " + unmatched_endpoints() +
                                         (clock_reader_.ready() ? "" : " clock"));
    status_.publish(msg::PROCESS_FAILED, "startup timeout");
    return 1;
  }
  status_.publish(msg::PROCESS_READY, "");
  auto last_progress = std::chrono::steady_clock::now();
  const auto stall = std::chrono::nanoseconds(scenario_.dds.stall_timeout_ns);
  const auto startup = std::chrono::nanoseconds(scenario_.dds.startup_timeout_ns);
  Every housekeeping(kHousekeepingPeriod);
  while (true) {
    // Blocked on the inputs of a tick whose clock is in: wake on anything.
    Waiter& waiter = clocks_.count(next_tick_) ? any_waiter_ : tick_waiter_;
    waiter.wait(kHousekeepingPeriod);
    if (housekeeping.due()) {
      if (stop_requested()) {
        events_.log(next_tick_, "stopped", "stop signal");
        finish();
        return 1;
      }
      for (const auto& rc : control_.poll()) {
        if (rc.verb() == msg::CONTROL_STOP) {
          events_.log(next_tick_, "stopped", "stop command: " + rc.reason().to_string());
          finish();
          return 0;
        }
      }
      // A lost lease alone may be a starved plant: it must also have sent no
      // clock for a lease. A dead plant is the launcher's to report anyway.
      if (!plant_watch_.poll_lost().empty() && !plant_lost_since_) plant_lost_since_ = std::chrono::steady_clock::now();
      if (plant_lost_since_ && last_clock_ < *plant_lost_since_ &&
          std::chrono::steady_clock::now() - *plant_lost_since_ > std::chrono::nanoseconds(scenario_.dds.lease_ns)) {
        events_.log(next_tick_, "plant_lost", "plant liveliness lost and no clock for a lease");
        finish();
        return 1;
      }
    }
    bool aborted = false;
    // A clock for a tick not yet handled replaces an earlier one of the same
    // tick: the plant republishes it when it drops a process mid-tick.
    clock_reader_.take_all([&](const msg::Clock& c, const fdds::SampleInfo&) {
      aborted = aborted || c.state() == msg::RUN_ABORTED;
      last_clock_ = std::chrono::steady_clock::now();
      plant_lost_since_.reset();
      if (restarted_) {
        next_tick_ = c.header().tick();  // a restarted process starts where the run is
        restarted_ = false;
      }
      if (c.header().tick() >= next_tick_) clocks_[c.header().tick()] = from_msg(c);
    });
    if (aborted) {
      events_.log(next_tick_, "stopped", "the plant aborted the run");
      finish();
      return 1;
    }
    drain_inputs();
    // Clocks come in order: a gap means the reader's history overflowed while
    // this process was stopped. In lockstep the plant got past those ticks
    // only without this process (it was out); in real time they are gone.
    // Either way it goes on from the oldest clock it has.
    if (!clocks_.empty() && !clocks_.count(next_tick_) && clocks_.begin()->first > next_tick_) {
      next_tick_ = clocks_.begin()->first;
    }
    for (auto it = clocks_.find(next_tick_); it != clocks_.end(); it = clocks_.find(next_tick_)) {
      const sim::ClockData clock = it->second;
      if (clock.finished()) {
        finish();
        return 0;
      }
      if (!in_run(clock)) {
        out_of_run(clock);  // the live set only grows at a new tick: this clock is final for us
      } else {
        announced_drop_ = false;
        if (!try_handle(clock)) break;
      }
      clocks_.erase(it);
      ++next_tick_;
      last_progress = std::chrono::steady_clock::now();
    }
    // Before tick 0 the plant may still be waiting for slower processes to start.
    if (std::chrono::steady_clock::now() - last_progress > (next_tick_ == 0 ? startup : stall)) {
      events_.log(next_tick_, "stalled", "no progress within the stall timeout");
      finish();
      return 1;
    }
  }
}

}  // namespace nmg::dds
