#include "nmg/dds/liveness.h"

#include <algorithm>
#include <stdexcept>

#include "nmg/dds/topics.h"

namespace nmg::dds {

namespace {
const std::string& watched_topic(const std::vector<ProcessId>& watched) {
  return watched.empty() ? kHeartbeatTopic : heartbeat_topic(watched.front().role);
}
}  // namespace

HeartbeatPublisher::HeartbeatPublisher(DdsContext& ctx)
    : writer_(ctx.writer<msg::HeartbeatPubSubType>(heartbeat_topic(ctx.self().role), QosClass::Heartbeat, 0)),
      self_(ctx.self()),
      period_ns_(ctx.config().heartbeat_ns),
      thread_([this] { run(); }) {}

HeartbeatPublisher::~HeartbeatPublisher() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

namespace {
std::int64_t steady_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

void HeartbeatPublisher::set_progress(Tick next_tick, IdMask missing_samples_of) {
  std::lock_guard<std::mutex> lock(progress_mutex_);
  tick_ = next_tick;
  missing_ = missing_samples_of;
}

void HeartbeatPublisher::handler_busy() { busy_since_ns_.store(steady_ns()); }

bool HeartbeatPublisher::making_progress(std::int64_t now_ns) const {
  const std::int64_t since = busy_since_ns_.load();
  return since == kIdle || now_ns - since < period_ns_;
}

void HeartbeatPublisher::run() {
  msg::Heartbeat hb;
  hb.role(static_cast<msg::Role>(self_.role));
  hb.id(self_.id);
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stop_) {
    if (making_progress(steady_ns())) {
      Tick k = 0;
      {
        std::lock_guard<std::mutex> progress(progress_mutex_);
        k = tick_;
        hb.missing_samples_of(missing_);
      }
      writer_.publish(hb, k);
    }
    wake_.wait_for(lock, std::chrono::nanoseconds(period_ns_), [this] { return stop_; });
  }
}

LivenessWatch::LivenessWatch(DdsContext& ctx, std::vector<ProcessId> watched)
    : watched_(std::move(watched)),
      reader_(ctx.reader<msg::HeartbeatPubSubType>(watched_topic(watched_), QosClass::Heartbeat, 0, this,
                                                   fdds::StatusMask::liveliness_changed())) {
  for (const auto& p : watched_) {
    if (heartbeat_topic(p.role) != watched_topic(watched_)) {
      throw std::logic_error("a LivenessWatch watches processes of one heartbeat topic");
    }
  }
}

void LivenessWatch::on_liveliness_changed(fdds::DataReader*, const fdds::LivelinessChangedStatus& status) {
  if (status.not_alive_count_change > 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    lost_handles_.push_back(status.last_publication_handle);
  }
}

LivenessWatch::~LivenessWatch() { reader_.raw()->set_listener(nullptr); }

std::optional<FollowerReport> LivenessWatch::report_of(ProcessId who) const {
  const auto it = reports_.find(who);
  if (it == reports_.end()) return std::nullopt;
  return it->second;
}

void LivenessWatch::forget(ProcessId who) {
  for (auto it = writer_of_.begin(); it != writer_of_.end();) {
    it = it->second == who ? writer_of_.erase(it) : std::next(it);
  }
  newest_writer_.erase(who);
  reports_.erase(who);
}

std::vector<ProcessId> LivenessWatch::poll_lost() {
  reader_.take_all([&](const msg::Heartbeat& hb, const fdds::SampleInfo& info) {
    const ProcessId who{static_cast<Role>(hb.role()), hb.id()};
    writer_of_[info.publication_handle] = who;
    newest_writer_[who] = info.publication_handle;
    reports_[who] = FollowerReport{hb.header().tick(), hb.missing_samples_of()};
  });
  std::vector<fdds::InstanceHandle_t> handles;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    handles.swap(lost_handles_);
  }
  std::vector<ProcessId> lost;
  for (const auto& h : handles) {
    auto it = writer_of_.find(h);
    if (it == writer_of_.end()) continue;
    // A restarted process has a new writer: the lease of its killed
    // predecessor running out says nothing about it.
    const bool current = newest_writer_[it->second] == h;
    if (current && std::find(watched_.begin(), watched_.end(), it->second) != watched_.end()) {
      lost.push_back(it->second);
    }
    writer_of_.erase(it);
  }
  return lost;
}

}  // namespace nmg::dds
