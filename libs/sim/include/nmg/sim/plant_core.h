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

  bool tick_complete() const { return barrier_.complete(); }
  const TickBarrier& barrier() const { return barrier_; }
  // Applies this tick's answers, advances the model one control period and
  // opens the next tick. Returns the breakers that changed state.
  std::vector<BreakerChange> advance();

  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;

 private:
  void open_tick();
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
};

}  // namespace nmg::sim
