#pragma once
// The plant's side of the lockstep: tick k is done when every live agent has
// sent its command for k and every live relay its breaker command for k.
#include "nmg/core/process_id.h"
#include "nmg/core/sim_time.h"

namespace nmg {

class TickBarrier {
 public:
  void begin(Tick k, IdMask agents, IdMask relays) {
    tick_ = k;
    waiting_agents_ = agents;
    waiting_relays_ = relays;
  }

  // An answer for tick t from a process; answers for other ticks are ignored.
  void answered(ProcessId who, Tick t) {
    if (t != tick_) return;
    clear(who);
  }

  // A process left the run: stop waiting for it.
  void drop(ProcessId who) { clear(who); }

  bool complete() const { return waiting_agents_ == 0 && waiting_relays_ == 0; }
  Tick tick() const { return tick_; }
  IdMask waiting_agents() const { return waiting_agents_; }
  IdMask waiting_relays() const { return waiting_relays_; }

 private:
  void clear(ProcessId who) {
    if (who.id < 1 || who.id > kMaxIds) return;
    if (who.role == Role::Agent) waiting_agents_ &= ~id_bit(who.id);
    if (who.role == Role::Relay) waiting_relays_ &= ~id_bit(who.id);
  }

  Tick tick_ = -1;
  IdMask waiting_agents_ = 0;
  IdMask waiting_relays_ = 0;
};

}  // namespace nmg
