#pragma once
// The plant process's side of the lockstep exchange, beside the followers'
// (follower_node.h): the time master of the run. Each tick: publish the
// measurements and the clock, wait (lockstep) until every live agent and
// relay has answered, apply the answers and advance the physics one control
// period. Drops processes that die (DDS liveliness, the launcher's word, or a
// stall) so that the run never hangs. The plant model is given to it
// (plant/main.cpp builds the one the scenario names), so the node framework
// knows no concrete model.
#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include "nmg/core/exchange_stats.h"
#include "nmg/dds/arrival_signal.h"
#include "nmg/dds/every.h"
#include "nmg/dds/liveness.h"
#include "nmg/dds/node_runtime.h"
#include "nmg/recording/closings_file.h"
#include "nmg/recording/csv_recorder.h"
#include "nmg/recording/event_log.h"
#include "nmg/recording/waveform_recorder.h"
#include "nmg/sim/closing_record.h"
#include "nmg/sim/plant_core.h"
#include "nmg/sim/plant_model.h"
#include "nmgPubSubTypes.h"

namespace nmg::dds {

class LeaderNode {
 public:
  // `closing_limits`: the verdict of the closing records (Table I and IEEE 1547).
  LeaderNode(const NodeArgs& args, const Scenario& s, std::unique_ptr<sim::PlantModel> model,
             const sim::ClosingLimits& closing_limits);
  // 0: the run completed; 1: it was stopped or failed.
  int run();

 private:
  bool start();
  void publish_tick();
  // The tick's clock: to the relays on the clock topic, and inside their
  // measurements to the agents in `to_agents`.
  void publish_clock(IdMask to_agents, bool aborted);
  // Waits until the tick's barrier completes; false if the run must stop.
  bool wait_for_answers();
  void take_answers();
  // Answers still owed for the current tick.
  int answers_missing() const;
  bool handle_control_and_liveness();
  void resend_to_joiners();
  void drop(ProcessId who, const std::string& reason);
  // The stall timeout ran out: drops the silent processes, or the senders of
  // samples lost on the way (their receivers' heartbeats say whose), stall_blame.h.
  void drop_whom_the_stall_is_blamed_on();
  void publish_breaker_changes(const std::vector<sim::BreakerChange>& changes);
  void write_timing() const;
  void wait_until_the_final_clock_is_delivered();
  void report_progress(bool force);

  const Scenario& scenario_;
  dds::NodeArgs args_;
  Wiring wiring_;
  dds::ArrivalSignal answers_;  // before ctx_: it outlives the readers that call it
  dds::DdsContext ctx_;
  recording::EventLog events_;
  dds::HeartbeatPublisher heartbeat_;
  dds::StatusWriter status_;
  dds::RunControlReader control_;
  dds::LivenessWatch watch_;
  dds::Every housekeeping_{dds::kHousekeepingPeriod};
  dds::Every resend_{std::chrono::milliseconds(200)};  // to processes that joined this tick
  sim::PlantCore core_;
  dds::Writer<msg::Clock> clock_writer_;
  dds::Writer<msg::BreakerStatus> breaker_status_writer_;
  std::vector<dds::Writer<msg::Measurement>> measurement_writers_;
  std::vector<dds::Reader<msg::Command>> command_readers_;
  std::vector<dds::Reader<msg::BreakerCommand>> breaker_command_readers_;
  dds::Reader<msg::ProcessStatus> status_reader_;
  // The status topic is shared; only a follower's own writer may say that it failed.
  std::map<ProcessId, dds::OwnerCheck> status_owners_;
  recording::CsvRecorder recorder_;
  std::unique_ptr<recording::WaveformRecorder> waveform_recorder_;  // only when the plant records waveforms
  recording::ClosingsFile closings_;
  IdMask ready_agents_ = 0, ready_relays_ = 0;
  bool stop_ = false;
  ExchangeStats exchange_{1, 0};  // sized for the scenario in the constructor
  std::chrono::steady_clock::time_point run_start_, last_progress_;
  msg::Clock clock_msg_;
  msg::Measurement measurement_msg_;
};

}  // namespace nmg::dds
