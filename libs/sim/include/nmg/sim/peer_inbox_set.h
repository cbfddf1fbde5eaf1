#pragma once
// The inboxes of one receiver on one stream, one per sender: filing, the
// completeness test of a tick, and the views of what each sender has
// delivered, with a dropped sender's data forgotten.
#include <algorithm>
#include <vector>

#include "nmg/core/peer_inbox.h"
#include "nmg/sim/agent_logic.h"

namespace nmg::sim {

template <class T>
class PeerInboxSet {
 public:
  void add(PeerInbox<T> box) { boxes_.push_back(std::move(box)); }

  void receive(std::uint16_t sender, Tick send_tick, const T& value) {
    for (auto& b : boxes_) {
      if (b.sender().id == sender) b.receive(send_tick, value);
    }
  }

  // Every live sender's samples due by the tick are in.
  bool complete_for(Tick k, IdMask live) const {
    return std::all_of(boxes_.begin(), boxes_.end(), [&](const PeerInbox<T>& b) {
      return !mask_has(live, b.sender().id) || b.complete_for(k);
    });
  }

  // Releases what is due by tick k into `views` (reused: no allocation once
  // sized). A sender not live at k is cleared and never used again.
  void release(Tick k, IdMask live, std::vector<NeighbourView<T>>& views) {
    views.clear();
    for (auto& b : boxes_) {
      const bool is_live = mask_has(live, b.sender().id);
      if (is_live) b.release(k);
      else b.clear();
      views.push_back(NeighbourView<T>{b.sender().id, is_live, b.latest()});
    }
  }

  std::size_t size() const { return boxes_.size(); }

 private:
  std::vector<PeerInbox<T>> boxes_;
};

}  // namespace nmg::sim
