#pragma once
// Which of the run's reserved participant-id slots a replacement (restarted)
// process takes. A slot is free when no running process holds it. Slots are
// handed out round robin from the one after the last taken, so a slot freed by
// a process that just died is reused last: Fast DDS peers keep its ports (and
// shared-memory port) for a while, and a newcomer on them would not be heard.
#include <optional>
#include <vector>

#include "nmg/core/process_id.h"

namespace nmg {

class ReplacementSlots {
 public:
  explicit ReplacementSlots(int slots) : holder_(static_cast<std::size_t>(slots)) {}

  // The slot `who` takes now, or nullopt when every slot is held by one of `running`.
  std::optional<int> take(ProcessId who, const std::vector<ProcessId>& running);

 private:
  std::vector<std::optional<ProcessId>> holder_;
  std::size_t next_ = 0;
};

}  // namespace nmg
