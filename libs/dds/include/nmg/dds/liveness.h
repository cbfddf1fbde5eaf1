#pragma once
// Process liveliness. Every process publishes heartbeats from a thread of
// its own (so a slow tick is never mistaken for a death) with
// MANUAL_BY_TOPIC liveliness; a watcher learns which writer is which process
// from the heartbeats and reports the ones whose lease ran out. On Fast DDS
// 2.9 AUTOMATIC liveliness misses a killed participant (brief section 6).
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "nmg/dds/dds_context.h"
#include "nmgPubSubTypes.h"

namespace nmg::dds {

class HeartbeatPublisher {
 public:
  explicit HeartbeatPublisher(DdsContext& ctx);
  ~HeartbeatPublisher();
  HeartbeatPublisher(const HeartbeatPublisher&) = delete;
  HeartbeatPublisher& operator=(const HeartbeatPublisher&) = delete;
  // The owner's progress, stamped into each heartbeat's header (any thread).
  void set_tick(Tick k) { tick_.store(k); }

 private:
  void run();
  std::atomic<Tick> tick_{0};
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
  // `who` was killed on schedule: the lease of its current writer running out
  // is expected and must not count against the process that replaces it.
  void forget(ProcessId who);

  void on_liveliness_changed(fdds::DataReader* reader, const fdds::LivelinessChangedStatus& status) override;

 private:
  std::vector<ProcessId> watched_;
  std::map<fdds::InstanceHandle_t, ProcessId> writer_of_;
  std::map<ProcessId, fdds::InstanceHandle_t> newest_writer_;  // the last to send a heartbeat
  std::mutex mutex_;
  std::vector<fdds::InstanceHandle_t> lost_handles_;  // filled by the DDS thread
  // Last: its listener (this object) may be called as soon as it exists.
  Reader<msg::Heartbeat> reader_;
};

}  // namespace nmg::dds
