#include "nmg/dds/follower_node.h"

#include <chrono>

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
      events_(sim::events_path(args.out_dir, self), to_string(self), args.run_epoch_ns, s.clock()),
      heartbeat_(ctx_),
      status_(ctx_),
      control_(ctx_),
      plant_watch_(ctx_, {ProcessId{Role::Plant, 0}}),
      clock_reader_(ctx_.reader<msg::ClockPubSubType>(kClockTopic, QosClass::TickStream, 1)) {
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
      if (!plant_watch_.poll_lost().empty()) {
        events_.log(next_tick_, "plant_lost", "plant liveliness lost");
        finish();
        return 1;
      }
    }
    bool aborted = false;
    // A clock for a tick not yet handled replaces an earlier one of the same
    // tick: the plant republishes it when it drops a process mid-tick.
    clock_reader_.take_all([&](const msg::Clock& c, const fdds::SampleInfo&) {
      aborted = aborted || c.state() == msg::RUN_ABORTED;
      if (c.header().tick() >= next_tick_) clocks_[c.header().tick()] = from_msg(c);
    });
    if (aborted) {
      events_.log(next_tick_, "stopped", "the plant aborted the run");
      finish();
      return 1;
    }
    drain_inputs();
    for (auto it = clocks_.find(next_tick_); it != clocks_.end(); it = clocks_.find(next_tick_)) {
      const sim::ClockData clock = it->second;
      if (!in_run(clock)) {
        events_.log(clock.tick, "dropped", "the plant no longer counts this process in the run");
        finish();
        return 1;
      }
      if (clock.finished()) {
        finish();
        return 0;
      }
      if (!try_handle(clock)) break;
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
