#pragma once
// Process liveliness. Every process publishes heartbeats from a thread of
// its own (so a slow tick is never mistaken for a death) with
// MANUAL_BY_TOPIC liveliness; a watcher learns which writer is which process
// from the heartbeats and reports the ones whose lease ran out. On Fast DDS
// 2.9 AUTOMATIC liveliness misses a killed participant (brief section 6).
// Liveliness is tied to progress: a beat is left out while the owner's tick
// handler has been busy for a whole heartbeat period without finishing a
// tick, so a process wedged inside its handler loses its lease like a
// stopped one, while one that waits for its inputs keeps it.
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "nmg/core/stall_blame.h"
#include "nmg/dds/dds_context.h"
#include "nmgPubSubTypes.h"

namespace nmg::dds {

class HeartbeatPublisher {
 public:
  explicit HeartbeatPublisher(DdsContext& ctx);
  ~HeartbeatPublisher();
  HeartbeatPublisher(const HeartbeatPublisher&) = delete;
  HeartbeatPublisher& operator=(const HeartbeatPublisher&) = delete;
  // The owner's progress, stamped into each heartbeat's header (any thread):
  // the next tick it will handle and the agents whose samples due by that
  // tick it still misses (whom a stall is blamed on, stall_blame.h).
  void set_progress(Tick next_tick, IdMask missing_samples_of = 0);
  void set_tick(Tick k) { set_progress(k); }
  // The owner's tick handler started, or finished a tick and goes on (any thread).
  void handler_busy();
  // The tick handler returned.
  void handler_idle() { busy_since_ns_.store(kIdle); }

 private:
  static constexpr std::int64_t kIdle = -1;
  void run();
  // Not when the handler has been busy since before the previous beat.
  bool making_progress(std::int64_t now_ns) const;
  std::mutex progress_mutex_;  // tick_ and missing_ change together
  Tick tick_ = 0;
  IdMask missing_ = 0;
  std::atomic<std::int64_t> busy_since_ns_{kIdle};
  Writer<msg::Heartbeat> writer_;
  ProcessId self_;
  std::int64_t period_ns_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false;
  std::thread thread_;
};

class LivenessWatch : public fdds::DataReaderListener {
 public:
  LivenessWatch(DdsContext& ctx, std::vector<ProcessId> watched);
  // Detaches the listener: the participant (deleted later) must never call
  // into a destroyed watch.
  ~LivenessWatch() override;
  LivenessWatch(const LivenessWatch&) = delete;
  LivenessWatch& operator=(const LivenessWatch&) = delete;

  // Learns writers from heartbeats and returns the watched processes that
  // lost liveliness since the last call. Main-loop thread only.
  std::vector<ProcessId> poll_lost();
  // What `who`'s newest heartbeat (taken by poll_lost) said, if any came.
  std::optional<FollowerReport> report_of(ProcessId who) const;
  // `who` was killed on schedule: the lease of its current writer running out
  // is expected and must not count against the process that replaces it.
  void forget(ProcessId who);

  void on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& status) override;

 private:
  std::vector<ProcessId> watched_;
  std::map<fdds::InstanceHandle_t, ProcessId> writer_of_;
  std::map<ProcessId, fdds::InstanceHandle_t> newest_writer_;  // the last to send a heartbeat
  std::map<ProcessId, FollowerReport> reports_;
  std::mutex mutex_;
  std::vector<fdds::InstanceHandle_t> lost_handles_;  // filled by the DDS thread
  // Last: its listener (this object) may be called as soon as it exists.
  Reader<msg::Heartbeat> reader_;
};

}  // namespace nmg::dds
