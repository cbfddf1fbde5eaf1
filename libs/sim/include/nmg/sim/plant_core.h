#pragma once
// The transport-free part of the plant process, the time master: the tick
// barrier, who is live, the breaker states, and the model between ticks.
// Membership is decided here only, and every process learns it from the
// clock sample of each tick, so all of them agree on who is live when.
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "nmg/core/tick_barrier.h"
#include "nmg/scenario/on_demand_short.h"
#include "nmg/scenario/wiring.h"
#include "nmg/sim/closing_record.h"
#include "nmg/sim/event_sink.h"
#include "nmg/sim/plant_model.h"

namespace nmg::sim {

struct BreakerChange {
  std::uint16_t breaker_id = 0;
  bool closed = false;
};

class PlantCore : public Recordable {
 public:
  // table1: the scenario's Table I limits as seen across a breaker, for the
  // closing records' verdict (closing_record.h).
  PlantCore(const Scenario& s, const Wiring& w, std::unique_ptr<PlantModel> model, EventSink events,
            ClosingLimits table1);

  Tick tick() const { return clock_.tick; }
  bool finished() const { return clock_.finished(); }
  // Clock and measurements of the current tick (state at t_k).
  const ClockData& clock() const { return clock_; }
  const std::vector<MeasurementData>& measurements() const { return measurements_; }

  // An answer for tick t computed at the tick's live-set version `version`;
  // one for an older version of the tick is ignored. Answers count in the
  // barrier at once and act at advance(), so a reopened tick starts clean.
  void on_command(Tick t, const CommandData& c, std::uint32_t version = 0);
  // trip: the relay's protection opens the breaker (logged as a trip; its
  // latch and the sides' sync checks start over, as for any plant opening).
  void on_breaker_command(Tick t, std::uint16_t breaker_id, bool close, bool trip = false, std::uint32_t version = 0);
  // A process left the run while the tick is open (lease, stall, the
  // launcher): the tick is reopened as if the fault schedule had taken the
  // process out at it: the clock's version goes up, this tick's answers are
  // discarded and every live process answers again (docs/protocol.md,
  // "Reopened ticks"). False if it was not live (nothing changed).
  bool drop(ProcessId who, const std::string& reason);
  // A dropped process asks to come back: it is in the run from the next tick,
  // unless the fault schedule keeps it out then.
  void request_rejoin(ProcessId who);
  // Processes that joined the run at the current tick (a resumed pause, a
  // restart, a granted rejoin): the node re-sends them this tick's inputs.
  IdMask joined_agents() const { return joined_agents_; }
  IdMask joined_relays() const { return joined_relays_; }

  // An on-demand short (`nmg fault DIR short`): applied from the start of the current
  // tick's period (the next advance), cleared after its duration or at the end of the run.
  // Logged as short_applied / short_cleared marked on demand, or as short_refused with the
  // reason (not a fault point, a phase the bus lacks, the point still busy). Not
  // reproducible: it acts at whatever tick the request arrives.
  void request_short(const OnDemandShort& r);

  bool tick_complete() const { return barrier_.complete(); }
  const TickBarrier& barrier() const { return barrier_; }
  // Applies this tick's answers, advances the model one control period and
  // opens the next tick. Returns the breakers that changed state.
  std::vector<BreakerChange> advance();
  // The closing records completed since the last call (each is also the
  // detail of its breaker_closed event); at the last tick, every one still open.
  std::vector<ClosingRecord> take_closing_records() { return std::exchange(finished_closings_, {}); }

  std::vector<std::string> record_columns() const override;
  void record_values(std::vector<double>& out) const override;
  // The model's raw waveforms of the last advance, if it records any.
  const WaveformSource* waveforms() const { return model_->waveforms(); }

 private:
  void open_tick();
  void apply_schedule();
  void take_out(ProcessId who, const std::string& reason);
  void reopen_tick();
  void apply_answers();
  void apply_command(Tick t, const CommandData& c);
  void apply_breaker_command(Tick t, std::uint16_t breaker_id, bool close, bool trip);
  void admit(ProcessId who, const std::string& reason);
  void trip_breakers_of(std::uint16_t ibr_id);
  IdMask breakers_of_mg_of(std::uint16_t ibr_id) const;
  void apply_due_commands();
  bool accepts(Tick answer_tick, std::uint32_t version) const;
  bool refused(const CommandData& c);
  void require_relay_reset(IdMask breakers);
  void publish_resets();
  void publish_and_wait_for_answers();
  void start_closing_record(std::uint16_t breaker_id);
  void collect_closing_records();
  void log_shorts_between(SimTimeNs from_ns, SimTimeNs to_ns);
  void log_short(const std::string& label, const ShortCircuitConfig& f, std::size_t measurement_index,
                 SimTimeNs from_ns, SimTimeNs to_ns);
  std::size_t breaker_index(std::uint16_t breaker_id) const;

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
  IdMask protection_trips_ = 0;  // relays' trips not yet applied
  // Fig. 4 end to end: a breaker the plant opened (or held open) on its own
  // is published in clock.breakers_reset until its relay answers open for a
  // tick at or after reset_since_; only a close sent after that answer
  // (reset_acked_) counts. So no latched close from before an opening ever
  // recloses a breaker (docs/protocol.md, "Breaker openings").
  IdMask reset_pending_ = 0;
  IdMask resets_before_tick_ = 0;  // breakers_reset of the previous tick's clock
  std::vector<Tick> reset_since_, reset_acked_;  // per breaker, in breaker_ids_ order
  IdMask close_refused_logged_ = 0;
  IdMask refusing_ = 0;  // IBRs whose last command was refused (logged once per run of them)
  // Closing records: the context at the closing, until the model's figures come.
  ClosingLimits table1_;
  std::vector<ClosingContext> open_closings_;
  std::vector<ClosingRecord> finished_closings_;
  // This tick's answers, in arrival order, until advance() applies them (reserved once).
  struct BreakerAnswer {
    Tick tick;
    std::uint16_t breaker_id;
    bool close, trip;
  };
  std::vector<std::pair<Tick, CommandData>> commands_in_;
  std::vector<BreakerAnswer> breaker_answers_in_;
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
  struct OnDemandShortRun {
    std::size_t point;  // in faults.fault_points
    ShortCircuitConfig fault;  // with the window the plant gave it
  };
  std::vector<OnDemandShortRun> on_demand_shorts_;  // as requested, for their events
};

}  // namespace nmg::sim
