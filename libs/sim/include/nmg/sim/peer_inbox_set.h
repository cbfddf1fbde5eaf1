#pragma once
// The inboxes of one receiver on one stream, one per sender: filing, the
// completeness test of a tick, and the views of what each sender has
// delivered, with a dropped sender's data forgotten. A sender that is live at
// tick k but was not at the receiver's previous tick (it rejoined, or the
// receiver itself is new or back from a pause) starts afresh at k: nothing it
// sent before k is waited for or used, the same in every process.
#include <algorithm>
#include <vector>

#include "nmg/core/peer_inbox.h"
#include "nmg/sim/agent_model.h"

namespace nmg::sim {

template <class T>
class PeerInboxSet {
 public:
  void add(PeerInbox<T> box) {
    boxes_.push_back(std::move(box));
    live_through_.push_back(kNever);
  }

  void receive(std::uint16_t sender, Tick send_tick, const T& value, std::uint32_t version = 0) {
    for (auto& b : boxes_) {
      if (b.sender().id == sender) b.receive(send_tick, value, version);
    }
  }

  // Every live sender's samples due by the tick are in (in their send ticks' final versions).
  bool complete_for(Tick k, IdMask live, const TickVersions& versions = {}) const {
    return missing_senders(k, live, versions) == 0;
  }

  // The live senders whose samples due by the tick are not all in (whom a stall is blamed on).
  IdMask missing_senders(Tick k, IdMask live, const TickVersions& versions = {}) const {
    IdMask missing = 0;
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      if (!mask_has(live, boxes_[i].sender().id) || live_through_[i] != k - 1) continue;  // out, or starting afresh
      if (!boxes_[i].complete_for(k, versions)) missing |= id_bit(boxes_[i].sender().id);
    }
    return missing;
  }

  // Releases what is due by tick k into `views` (reused: no allocation once
  // sized). A sender not live at k is cleared and never used again.
  void release(Tick k, IdMask live, std::vector<NeighbourView<T>>& views) {
    views.clear();
    for (std::size_t i = 0; i < boxes_.size(); ++i) {
      PeerInbox<T>& b = boxes_[i];
      const bool is_live = mask_has(live, b.sender().id);
      if (is_live) {
        if (live_through_[i] != k - 1) b.restart_from(k);
        b.release(k);
        live_through_[i] = k;
      } else {
        b.clear();
      }
      views.push_back(NeighbourView<T>{b.sender().id, is_live, b.latest()});
    }
  }

  std::size_t size() const { return boxes_.size(); }

 private:
  static constexpr Tick kNever = -2;
  std::vector<PeerInbox<T>> boxes_;
  std::vector<Tick> live_through_;  // last tick released with the sender live
};

}  // namespace nmg::sim
