#pragma once
// One IBR agent's control law, called once per control tick with everything
// the link model lets it see. Implementations: the stand-in (protocol tests)
// and the paper's controller.
#include <memory>
#include <optional>
#include <vector>

#include "nmg/core/peer_inbox.h"
#include "nmg/sim/event_sink.h"
#include "nmg/sim/recordable.h"
#include "nmg/sim/sample_data.h"

namespace nmg::sim {

template <class T>
struct NeighbourView {
  std::uint16_t ibr_id = 0;
  bool live = false;                      // in the run at this tick
  std::optional<HeldSample<T>> latest;    // newest sample the link let through
  Tick age_ticks(Tick now) const { return latest ? now - latest->send_tick : -1; }
};

struct AgentTickInput {
  ClockData clock;
  MeasurementData measurement;
  std::vector<NeighbourView<ConsensusData>> consensus;  // communication neighbours
  std::vector<NeighbourView<SyncData>> sync;            // physically adjacent IBRs
};

struct AgentTickOutput {
  CommandData command;
  ConsensusData consensus;  // published only when the T_com schedule fires
  SyncData sync;
  std::vector<LogicEvent> events;  // milestones of this tick (AgentCore adds the sync flags' own)
};

class AgentModel : public Recordable {
 public:
  virtual AgentTickOutput step(const AgentTickInput& in) = 0;
  // Called before step() when this agent is in the run again after missing
  // ticks (back from a pause, or restarted mid-run): set a safe state from
  // what it measures now, not from where it stopped or from zeros.
  virtual void rejoin(const AgentTickInput& in) { (void)in; }
  // For redoing a reopened tick (docs/protocol.md, "Reopened ticks"): a copy
  // made once, then brought to this model's state before each tick.
  virtual std::unique_ptr<AgentModel> clone() const = 0;
  virtual void assign_from(const AgentModel& other) = 0;
};

// A model whose state is its value: the copy above is its copy assignment,
// which reuses the copy's storage (nothing allocated per tick once sized).
template <class Derived, class Base>
class CopyableModel : public Base {
 public:
  std::unique_ptr<Base> clone() const override { return std::make_unique<Derived>(static_cast<const Derived&>(*this)); }
  void assign_from(const Base& other) override { static_cast<Derived&>(*this) = static_cast<const Derived&>(other); }
};

// `copy` brought to `model`'s state: cloned the first time, assigned in place after.
template <class Model>
void copy_model_into(std::unique_ptr<Model>& copy, const Model& model) {
  if (copy) copy->assign_from(model);
  else copy = model.clone();
}

}  // namespace nmg::sim
