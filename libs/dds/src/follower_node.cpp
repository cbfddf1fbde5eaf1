#include "nmg/dds/follower_node.h"

#include <chrono>
#include <csignal>
#include <thread>
#include <utility>

#include <spdlog/spdlog.h>

#include "nmg/dds/conversions.h"
#include "nmg/dds/every.h"
#include "nmg/dds/topics.h"
#include "nmg/recording/output_files.h"

namespace nmg::dds {

FollowerNode::FollowerNode(const NodeArgs& args, const Scenario& s, ProcessId self, ClockSource clocks)
    : scenario_(s),
      self_(self),
      runner_([this] { step(); }),
      input_listener_(*this),
      ctx_(participant_spec(args, s, self), s.dds),
      events_(recording::events_path(args.out_dir, self), to_string(self), args.run_epoch_ns, s.clock(), args.restarted),
      heartbeat_(ctx_),
      status_(ctx_),
      control_(ctx_),
      plant_watch_(ctx_, {ProcessId{Role::Plant, 0}}),
      restarted_(args.restarted) {
  if (clocks == ClockSource::ClockTopic) clock_reader_ = input_reader<msg::ClockPubSubType>(kClockTopic, ProcessId{Role::Plant, 0}, 1);
  // Run control and heartbeats are polled (kHousekeepingPeriod), not waited
  // on: heartbeats would wake every follower for every process's heartbeat.
}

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
  auto clock_ready = [&] { return !clock_reader_ || clock_reader_->ready(); };
  if (!wait_for([&] { return clock_ready() && endpoints_ready(); }, scenario_.dds.startup_timeout_ns)) {
    events_.log(0, "startup_failed", "endpoints did not match within the startup timeout: " + unmatched_endpoints() +
                                         (clock_ready() ? "" : " clock"));
    status_.publish(msg::PROCESS_FAILED, "startup timeout");
    return 1;
  }
  status_.publish(msg::PROCESS_READY, "");
  {
    std::lock_guard<std::mutex> lock(runner_.mutex());
    last_progress_ = std::chrono::steady_clock::now();
    active_ = true;
  }
  while (true) {
    runner_.poke();  // samples that came before the start, or while this thread held the lock
    std::unique_lock<std::mutex> lock(runner_.mutex());
    leave_signal_.wait_for(lock, kHousekeepingPeriod, [&] { return exit_code_.has_value(); });
    if (!exit_code_) keep_house();
    if (exit_code_) {
      active_ = false;  // under the lock: no step runs after this
      return *exit_code_;
    }
  }
}

void FollowerNode::leave(int code, const std::string& kind, const std::string& detail) {
  events_.log(next_tick_, kind, detail);
  // A failure mid-run tells the plant, which drops this process at once: with
  // no launcher to report the exit (`nmg node`, docs/deployment.md) it would
  // otherwise wait for the stall timeout, since an orderly exit loses no lease.
  // Bounded wait for its delivery: a dead plant never acknowledges (chosen: 1 s, a few
  // retransmissions on a lossy link, and short beside the 20 s stall timeout it saves).
  constexpr std::int64_t kFailureNoticeWaitNs = 1'000'000'000;
  if (code != 0 && active_) status_.publish_and_wait(msg::PROCESS_FAILED, kind + ": " + detail, kFailureNoticeWaitNs);
  end_run(code);
}

void FollowerNode::end_run(int code) {
  settle();
  finish();
  exit_code_ = code;
  leave_signal_.notify_one();
}

void FollowerNode::keep_house() {
  if (stop_requested()) return leave(1, "stopped", "stop signal");
  for (const auto& rc : control_.poll()) {
    if (rc.verb() == msg::CONTROL_STOP) return leave(0, "stopped", "stop command: " + rc.reason().to_string());
  }
  const auto now = std::chrono::steady_clock::now();
  // A lost lease alone may be a starved plant: it must also have sent no
  // clock for a lease. A dead plant is the launcher's to report anyway.
  if (!plant_watch_.poll_lost().empty() && !plant_lost_since_) plant_lost_since_ = now;
  if (plant_lost_since_ && last_clock_ < *plant_lost_since_ &&
      now - *plant_lost_since_ > std::chrono::nanoseconds(scenario_.dds.lease_ns)) {
    return leave(1, "plant_lost", "plant liveliness lost and no clock for a lease");
  }
  // Before tick 0 the plant may still be waiting for slower processes to start.
  // Later, the plant's stall timeout acts first (it drops whom the stall is
  // blamed on, maybe not this process); a lease after it, the plant is stuck.
  const auto limit =
      next_tick_ == 0 ? scenario_.dds.startup_timeout_ns : scenario_.dds.stall_timeout_ns + scenario_.dds.lease_ns;
  if (now - last_progress_ > std::chrono::nanoseconds(limit)) {
    leave(1, "stalled", "no progress within the stall timeout");
  }
}

void FollowerNode::clock_arrived(const sim::ClockData& c) {
  aborted_ = aborted_ || c.aborted;
  last_clock_ = std::chrono::steady_clock::now();
  plant_lost_since_.reset();
  if (restarted_) {
    next_tick_ = c.tick;  // a restarted process starts where the run is
    restarted_ = false;
  }
  // The plant reopens a tick when it drops a process mid-tick, with its clock
  // at a higher version: the newest replaces an earlier one of a tick not
  // yet handled, and a tick handled but not yet final is redone with it.
  if (unsettled_ && c.tick == handled_.tick && c.version > handled_.version) {
    if (!reopened_ || c.version > reopened_->version) reopened_ = c;
    return;
  }
  if (c.tick < next_tick_) return;
  const auto it = clocks_.find(c.tick);
  if (it == clocks_.end()) clocks_.emplace(c.tick, c);
  else if (c.version >= it->second.version) it->second = c;
}

void FollowerNode::settle() {
  if (!unsettled_) return;
  unsettled_ = false;
  tick_settled(handled_.tick);
}

void FollowerNode::redo(const sim::ClockData& c) {
  undo_tick(c.tick);
  unsettled_ = false;
  next_tick_ = c.tick;
  clocks_[c.tick] = c;
  heartbeat_.set_tick(next_tick_);
  events_.log(c.tick, "tick_redone", "the plant reopened the tick at version " + std::to_string(c.version));
}

namespace {
// While a step runs, heartbeats hold off once it lasts a heartbeat period without finishing a tick (liveness.h).
class BusyHandler {
 public:
  explicit BusyHandler(HeartbeatPublisher& hb) : hb_(hb) { hb_.handler_busy(); }
  ~BusyHandler() { hb_.handler_idle(); }
  BusyHandler(const BusyHandler&) = delete;
  BusyHandler& operator=(const BusyHandler&) = delete;

 private:
  HeartbeatPublisher& hb_;
};
}  // namespace

void FollowerNode::step() {
  if (!active_ || exit_code_) return;
  const BusyHandler busy(heartbeat_);
  aborted_ = false;
  if (clock_reader_) {
    clock_reader_->take_all([&](const msg::Clock& c, const fdds::SampleInfo&) { clock_arrived(clock_from_msg(c)); });
  }
  drain_inputs();
  if (aborted_) return leave(1, "stopped", "the plant aborted the run");
  if (reopened_) redo(*std::exchange(reopened_, std::nullopt));
  // Clocks come in order: a gap means the reader's history overflowed while
  // this process was stopped. In lockstep the plant got past those ticks
  // only without this process (it was out); in real time they are gone.
  // Either way it goes on from the oldest clock it has.
  if (!clocks_.empty() && !clocks_.count(next_tick_) && clocks_.begin()->first > next_tick_) {
    next_tick_ = clocks_.begin()->first;
  }
  for (auto it = clocks_.find(next_tick_); it != clocks_.end(); it = clocks_.find(next_tick_)) {
    const sim::ClockData clock = it->second;
    settle();  // a clock of a later tick: the one handled last is final
    if (clock.finished()) return end_run(0);
    if (!in_run(clock)) {
      out_of_run(clock);  // the live set only grows at a new tick: this clock is final for us
    } else {
      announced_drop_ = false;
      if (test_hooks_.has(TestHooks::Kind::Hang, self_, clock.tick)) hang(clock.tick);
      if (!try_handle(clock)) {
        heartbeat_.set_progress(next_tick_, missing_senders(clock));
        break;
      }
      unsettled_ = true;
      handled_ = {clock.tick, clock.version};
    }
    clocks_.erase(it);
    ++next_tick_;
    heartbeat_.set_tick(next_tick_);
    heartbeat_.handler_busy();  // a tick done: progress
    last_progress_ = std::chrono::steady_clock::now();
  }
}

void FollowerNode::hang(Tick k) {
  events_.log(k, "test_hang", "test hook: blocks forever inside its handler of this tick");
  while (true) std::this_thread::sleep_for(std::chrono::hours(1));
}

}  // namespace nmg::dds
