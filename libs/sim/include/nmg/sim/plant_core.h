#pragma once
// The transport-free part of the plant process, the time master: the tick
// barrier, who is live, the breaker states, and the model between ticks.
// Membership is decided here only, and every process learns it from the
// clock sample of each tick, so all of them agree on who is live when.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nmg/core/tick_barrier.h"
#include "nmg/scenario/wiring.h"
#include "nmg/sim/event_sink.h"
#include "nmg/sim/plant_model.h"

namespace nmg::sim {

struct BreakerChange {
  std::uint16_t breaker_id = 0;
  bool closed = false;
};

class PlantCore : public Recordable {
 public:
  PlantCore(const Scenario& s, const Wiring& w, std::unique_ptr<PlantModel> model, EventSink events);

  Tick tick() const { return clock_.tick; }
  bool finished() const { return clock_.finished(); }
  // Clock and measurements of the current tick (state at t_k).
  const ClockData& clock() const { return clock_; }
  const std::vector<MeasurementData>& measurements() const { return measurements_; }

  void on_command(Tick t, const CommandData& c);
  void on_breaker_command(Tick t, std::uint16_t breaker_id, bool close);
  // A process left the run: drop it from the barrier and from the next clocks.
  void drop(ProcessId who, const std::string& reason);
  // A dropped process asks to come back: it is in the run from the next tick,
  // unless the fault schedule keeps it out then.
  void request_rejoin(ProcessId who);
  // Processes that joined the run at the current tick (a resumed pause, a
  // restart, a granted rejoin): the node re-sends them this tick's inputs.
  IdMask joined_agents() const { return joined_agents_; }
  IdMask joined_relays() const { return joined_relays_; }

  bool tick_complete() const { return barrier_.complete(); }
  const TickBarrier& barrier() const { return barrier_; }
  // Applies this tick's answers, advances the model one control period and
  // opens the next tick. Returns the breakers that changed state.
  std::vector<BreakerChange> advance();

  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;
  // The model's raw waveforms of the last advance, if it records any.
  const WaveformSource* waveforms() const { return model_->waveforms(); }

 private:
  void open_tick();
  void apply_schedule();
  void admit(ProcessId who, const std::string& reason);
  void trip_breakers_of(std::uint16_t ibr_id);
  IdMask breakers_of_mg_of(std::uint16_t ibr_id) const;
  void apply_due_commands();
  bool accepts(Tick answer_tick) const;

  const Scenario& scenario_;
  std::unique_ptr<PlantModel> model_;
  EventSink events_;
  ClockData clock_;
  TickBarrier barrier_;
  std::vector<MeasurementData> measurements_;
  std::vector<std::uint16_t> ibr_ids_;
  std::vector<std::uint16_t> breaker_ids_;
  IdMask desired_closed_ = 0;
  IdMask tripped_ = 0;  // opened by the lost-agent policy; relays cannot close them
  IdMask rejoin_agents_ = 0, rejoin_relays_ = 0;  // admitted at the next tick
  IdMask joined_agents_ = 0, joined_relays_ = 0;
  // Commands the fault schedule delays, applied at their due tick; per IBR
  // the newest sent wins, as in the inboxes.
  struct PendingCommand {
    Tick due_tick;
    Tick send_tick;
    CommandData command;
  };
  std::vector<PendingCommand> pending_commands_;
  std::vector<Tick> applied_send_tick_;  // per IBR, in ibr_ids_ order
};

}  // namespace nmg::sim
