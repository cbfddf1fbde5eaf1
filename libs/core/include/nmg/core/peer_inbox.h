#pragma once
// What one receiver holds from one sender on one stream, gated by the link
// model. Samples from a sender arrive in order (one reliable writer), so all
// scheduled samples up to the highest received send tick are in; the inbox is
// complete for tick k when no scheduled, delivered sample due by k is still
// missing. Physical delivery order therefore never changes what is used.
// A sender that redoes a reopened tick sends its samples of that tick again
// at a higher version (docs/protocol.md, "Reopened ticks"): the newer
// replaces the older, and a tick waits for the final version's.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <optional>

#include "nmg/core/link_model.h"
#include "nmg/core/periodic_schedule.h"
#include "nmg/core/tick_versions.h"

namespace nmg {

template <class T>
struct HeldSample {
  Tick send_tick = 0;
  T value{};
};

template <class T>
class PeerInbox {
 public:
  PeerInbox(ProcessId sender, ProcessId receiver, Stream stream, PeriodicSchedule sender_schedule,
            const LinkModel& link)
      : sender_(sender), receiver_(receiver), stream_(stream), schedule_(sender_schedule), link_(&link) {}

  ProcessId sender() const { return sender_; }

  // A sample physically arrived, computed at the send tick's live-set
  // version. Samples the link model loses are dropped here.
  void receive(Tick send_tick, const T& value, std::uint32_t version = 0) {
    if (send_tick == highest_received_ && version > highest_version_) return supersede(send_tick, value, version);
    if (send_tick <= highest_received_) return;  // duplicate or from an earlier incarnation
    highest_received_ = send_tick;
    highest_version_ = version;
    const Delivery d = link_->decide(stream_, sender_, receiver_, send_tick);
    if (d.delivered) pending_.push_back(Pending{d.due_tick, version, HeldSample<T>{send_tick, value}});
  }

  // True when every sample the link model makes due by tick k is in, each in
  // its send tick's final version.
  bool complete_for(Tick k, const TickVersions& versions = {}) const {
    for (Tick s = highest_received_ + 1; s <= k - 1; ++s) {
      if (!schedule_.fires_at(s)) continue;
      const Delivery d = link_->decide(stream_, sender_, receiver_, s);
      if (d.delivered && d.due_tick <= k) return false;
    }
    if (!versions.any()) return true;
    return std::none_of(pending_.begin(), pending_.end(), [&](const Pending& p) {
      return p.due_tick <= k && p.version < versions.of(p.sample.send_tick);
    });
  }

  // Makes the samples due by tick k usable; the newest sent wins, so a late
  // old sample never overwrites a newer one.
  void release(Tick k) {
    for (auto it = pending_.begin(); it != pending_.end();) {
      if (it->due_tick <= k) {
        if (!latest_ || it->sample.send_tick > latest_->send_tick) latest_ = it->sample;
        it = pending_.erase(it);
      } else {
        ++it;
      }
    }
  }

  // Forget everything, e.g. when the sender is dropped from the run.
  void clear() {
    pending_.clear();
    latest_.reset();
  }

  // The sender (or this receiver) is back in the run from tick k: forget what
  // was sent before k and expect none of it, since it may never come. What
  // was sent at k or later stays, however early it physically arrived.
  void restart_from(Tick k) {
    pending_.erase(std::remove_if(pending_.begin(), pending_.end(),
                                  [k](const Pending& p) { return p.sample.send_tick < k; }),
                   pending_.end());
    latest_.reset();
    if (highest_received_ < k - 1) {
      highest_received_ = k - 1;
      highest_version_ = kNoVersion;  // no version of k - 1 is expected either
    }
  }

  const std::optional<HeldSample<T>>& latest() const { return latest_; }

 private:
  static constexpr std::uint32_t kNoVersion = UINT32_MAX;
  struct Pending {
    Tick due_tick;
    std::uint32_t version;
    HeldSample<T> sample;
  };

  // The sender redid the tick of its last sample: its newer sample replaces it
  // (the link model decides by send tick, so it is due when the older was).
  void supersede(Tick send_tick, const T& value, std::uint32_t version) {
    highest_version_ = version;
    for (Pending& p : pending_) {
      if (p.sample.send_tick != send_tick) continue;
      p.version = version;
      p.sample.value = value;
    }
  }

  ProcessId sender_, receiver_;
  Stream stream_;
  PeriodicSchedule schedule_;
  const LinkModel* link_;
  Tick highest_received_ = -1;
  std::uint32_t highest_version_ = 0;  // of the sample of highest_received_
  std::deque<Pending> pending_;
  std::optional<HeldSample<T>> latest_;
};

}  // namespace nmg
