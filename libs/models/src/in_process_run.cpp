#include "nmg/models/in_process_run.h"

#include <chrono>
#include <memory>
#include <stdexcept>

#include "nmg/models/model_factory.h"
#include "nmg/models/paper_params.h"
#include "nmg/recording/closings_file.h"
#include "nmg/sim/agent_core.h"
#include "nmg/recording/csv_recorder.h"
#include "nmg/recording/waveform_recorder.h"
#include "nmg/recording/event_log.h"
#include "nmg/recording/output_files.h"
#include "nmg/recording/progress_file.h"
#include "nmg/recording/short_requests.h"
#include "nmg/sim/plant_core.h"
#include "nmg/sim/relay_core.h"

namespace nmg::models {

using namespace nmg::sim;        // the cores this runner drives
using namespace nmg::recording;  // and the files they write, as the DDS nodes do

InProcessStats run_in_process(const Scenario& s, const std::string& out_dir, std::int64_t run_epoch_ns,
                              const std::function<bool()>& stop_requested) {
  const Wiring wiring = make_wiring(s);
  const LinkModel link = make_link_model(s);
  const bool write = !out_dir.empty();
  const ProcessId plant_id{Role::Plant, 0};
  std::unique_ptr<EventLog> plant_events;
  if (write) plant_events = std::make_unique<EventLog>(events_path(out_dir, plant_id), "plant", run_epoch_ns, s.clock());
  PlantCore plant(
      s, wiring, make_plant_model(s),
      [&](Tick k, const std::string& kind, const std::string& detail) {
        if (plant_events) plant_events->log(k, kind, detail);
      },
      table1_closing_limits(s));
  std::unique_ptr<ClosingsFile> closings;
  if (write) closings = std::make_unique<ClosingsFile>(closings_path(out_dir), s.clock());

  // One event log per process, as the DDS run writes them.
  std::vector<std::unique_ptr<EventLog>> logs;
  const auto sink_of = [&](ProcessId who) -> EventSink {
    if (!write) return {};
    logs.push_back(std::make_unique<EventLog>(events_path(out_dir, who), to_string(who), run_epoch_ns, s.clock()));
    EventLog* log = logs.back().get();
    return [log](Tick k, const std::string& kind, const std::string& detail) { log->log(k, kind, detail); };
  };
  std::vector<AgentCore> agents;
  std::vector<RelayCore> relays;
  std::vector<EventSink> agent_sinks;  // kept: a restarted agent continues its predecessor's log
  for (const auto& i : s.ibrs) {
    agent_sinks.push_back(sink_of({Role::Agent, i.id}));
    agents.emplace_back(s, wiring, link, i.id, make_agent_model(s, i.id), agent_sinks.back());
  }
  for (const auto& b : s.breakers) {
    relays.emplace_back(s, wiring, link, b.id, make_relay_model(s, b.id), sink_of({Role::Relay, b.id}));
  }

  // One recorder per agent and per relay; a restarted agent's replaces its
  // predecessor's and appends to the same file, as the restarted process does.
  std::vector<std::unique_ptr<CsvRecorder>> recorders;
  std::unique_ptr<CsvRecorder> plant_rec;
  const auto recorder_of = [&](ProcessId who, const Recordable& source, bool append) {
    return write ? std::make_unique<CsvRecorder>(timeseries_path(out_dir, who), source, s.clock(),
                                                 s.record_decimation, append)
                 : nullptr;
  };
  if (write) plant_rec = std::make_unique<CsvRecorder>(timeseries_path(out_dir, plant_id), plant, s.clock(), s.record_decimation);
  const auto waveform_rec = write ? open_waveform_recorder(out_dir, plant.waveforms()) : nullptr;
  for (const auto& a : agents) recorders.push_back(recorder_of({Role::Agent, a.id()}, a.logic(), false));
  for (const auto& r : relays) recorders.push_back(recorder_of({Role::Relay, r.id()}, r.logic(), false));
  const FaultSchedule& faults = s.faults.processes;

  InProcessStats stats;
  stats.tick_ns.reserve(static_cast<std::size_t>(s.last_tick()));
  // The progress file, as the plant process writes it: the tests and `nmg fault` wait on it.
  const auto run_start = std::chrono::steady_clock::now();
  auto last_progress = run_start - std::chrono::seconds(1);
  const auto report_progress = [&](bool force) {
    const auto now = std::chrono::steady_clock::now();
    if (!write || (!force && now - last_progress < std::chrono::milliseconds(200))) return;
    last_progress = now;
    write_progress(out_dir, {plant.tick(), plant.clock().last_tick, s.clock().seconds_of(plant.tick()),
                             std::chrono::duration<double>(now - run_start).count()});
  };
  const bool takes_short_requests = write && !s.faults.fault_points.empty();
  while (true) {
    const ClockData clock = plant.clock();
    if (plant_rec) plant_rec->record(clock.tick);
    if (clock.finished()) break;
    if (stop_requested && stop_requested()) {
      stats.stopped = true;
      break;
    }
    report_progress(false);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t a = 0; a < agents.size(); ++a) {
      const ProcessId who{Role::Agent, agents[a].id()};
      if (!mask_has(clock.live_agents, who.id)) continue;  // killed or paused: it sends nothing
      if (faults.restarts_at(who, clock.tick)) {
        recorders[a].reset();  // flushes the predecessor's rows first
        agents[a] = AgentCore(s, wiring, link, who.id, make_agent_model(s, who.id), agent_sinks[a]);
        recorders[a] = recorder_of(who, agents[a].logic(), true);
      }
      if (!agents[a].ready(clock)) throw std::logic_error("in-process agent not ready: protocol error");
      const AgentPublish pub = agents[a].handle(clock, plant.measurements()[a]);
      if (recorders[a]) recorders[a]->record(clock.tick);
      plant.on_command(clock.tick, pub.command);
      for (auto& other : agents) {
        other.on_sync(clock.tick, pub.sync);
        if (pub.consensus) other.on_consensus(clock.tick, *pub.consensus);
      }
      for (auto& r : relays) r.on_sync(clock.tick, pub.sync);
    }
    for (std::size_t r = 0; r < relays.size(); ++r) {
      if (!mask_has(clock.live_relays, relays[r].id())) continue;
      if (!relays[r].ready(clock)) throw std::logic_error("in-process relay not ready: protocol error");
      const sim::BreakerDecision d = relays[r].handle(clock);
      if (recorders[agents.size() + r]) recorders[agents.size() + r]->record(clock.tick);
      plant.on_breaker_command(clock.tick, relays[r].id(), d.close, d.trip);
    }
    if (!plant.tick_complete()) throw std::logic_error("in-process tick incomplete: protocol error");
    if (takes_short_requests)
      for (const OnDemandShort& r : take_short_requests(out_dir)) plant.request_short(r);
    plant.advance();
    const std::vector<ClosingRecord> records = plant.take_closing_records();
    if (closings) closings->write(records);
    stats.tick_ns.push_back(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
    if (waveform_rec) waveform_rec->record();
    ++stats.ticks;
  }
  report_progress(true);
  return stats;
}

}  // namespace nmg::models
