#include "nmg/dds/leader_node.h"

#include <algorithm>
#include <bit>
#include <fstream>
#include <thread>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "nmg/dds/conversions.h"
#include "nmg/dds/duration.h"
#include "nmg/dds/every.h"
#include "nmg/dds/topics.h"
#include "nmg/recording/output_files.h"
#include "nmg/recording/progress_file.h"
#include "nmg/recording/short_requests.h"

namespace nmg::dds {

using dds::QosClass;
using SteadyClock = std::chrono::steady_clock;

namespace {

// A window per simulated minute, and room for every minute's median: add() never allocates.
ExchangeStats exchange_stats_for(const Scenario& s) {
  const auto ticks_per_minute =
      static_cast<std::size_t>(std::max<std::int64_t>(1, 60 * kNsPerSecond / s.clock().period_ns));
  return ExchangeStats(ticks_per_minute, static_cast<std::size_t>(s.last_tick()) / ticks_per_minute + 2);
}

std::vector<ProcessId> watched_processes(const Scenario& s) {
  std::vector<ProcessId> w;
  for (const auto& i : s.ibrs) w.push_back({Role::Agent, i.id});
  for (const auto& b : s.breakers) w.push_back({Role::Relay, b.id});
  return w;
}

int follower_count(const Scenario& s) { return static_cast<int>(s.ibrs.size() + s.breakers.size()); }
int relay_count(const Scenario& s) { return static_cast<int>(s.breakers.size()); }

}  // namespace

LeaderNode::LeaderNode(const NodeArgs& args, const Scenario& s, std::unique_ptr<sim::PlantModel> model,
                       const sim::ClosingLimits& closing_limits)
    : scenario_(s),
      args_(args),
      wiring_(make_wiring(s)),
      ctx_(dds::participant_spec(args, s, ProcessId{Role::Plant, 0}), s.dds),
      events_(recording::events_path(args.out_dir, {Role::Plant, 0}), "plant", args.run_epoch_ns, s.clock()),
      heartbeat_(ctx_),
      status_(ctx_),
      control_(ctx_),
      watch_(ctx_, watched_processes(s)),
      core_(s, wiring_, std::move(model),
            [this](Tick k, const std::string& kind, const std::string& detail) { events_.log(k, kind, detail); },
            closing_limits),
      clock_writer_(ctx_.writer<msg::ClockPubSubType>(dds::kClockTopic, QosClass::TickStream, relay_count(s))),
      breaker_status_writer_(ctx_.writer<msg::BreakerStatusPubSubType>(dds::kBreakerStatusTopic, QosClass::State, 0)),
      status_reader_(ctx_.reader<msg::ProcessStatusPubSubType>(dds::kProcessStatusTopic, QosClass::State, 0)),
      recorder_(recording::timeseries_path(args.out_dir, {Role::Plant, 0}), core_, s.clock(), s.record_decimation),
      waveform_recorder_(recording::open_waveform_recorder(args.out_dir, core_.waveforms())),
      closings_(recording::closings_path(args.out_dir), s.clock()) {
  // Only agent i writes nmg/command/<i>, only relay b nmg/breaker_command/<b> (docs/protocol.md, "Who may write").
  const dds::ForeignWriterSink foreign = [this](const std::string& detail) {
    events_.log(core_.tick(), "foreign_writer", detail);
    spdlog::warn("foreign writer ignored: {}", detail);
  };
  for (const auto& i : s.ibrs) {
    measurement_writers_.push_back(
        ctx_.writer<msg::MeasurementPubSubType>(dds::measurement_topic(i.id), QosClass::TickStream, 1));
    const std::string topic = dds::command_topic(i.id);
    command_readers_.push_back(ctx_.reader<msg::CommandPubSubType>(topic, QosClass::TickStream, 1, &answers_,
                                                                   dds::fdds::StatusMask::data_available()));
    command_readers_.back().only_from(ctx_.owner_check({Role::Agent, i.id}, topic, foreign));
    status_owners_.emplace(ProcessId{Role::Agent, i.id}, ctx_.owner_check({Role::Agent, i.id}, dds::kProcessStatusTopic, foreign));
  }
  for (const auto& b : s.breakers) {
    const std::string topic = dds::breaker_command_topic(b.id);
    breaker_command_readers_.push_back(ctx_.reader<msg::BreakerCommandPubSubType>(
        topic, QosClass::TickStream, 1, &answers_, dds::fdds::StatusMask::data_available()));
    breaker_command_readers_.back().only_from(ctx_.owner_check({Role::Relay, b.id}, topic, foreign));
    status_owners_.emplace(ProcessId{Role::Relay, b.id}, ctx_.owner_check({Role::Relay, b.id}, dds::kProcessStatusTopic, foreign));
  }
  // Run control and heartbeats are polled every kHousekeepingPeriod rather
  // than waking the plant.
  exchange_ = exchange_stats_for(s);
}

bool LeaderNode::start() {
  auto all_ready = [&] {
    status_reader_.take_all([&](const msg::ProcessStatus& st, const dds::fdds::SampleInfo&) {
      if (st.state() != msg::PROCESS_READY) return;
      if (st.role() == msg::ROLE_AGENT) ready_agents_ |= id_bit(st.id());
      if (st.role() == msg::ROLE_RELAY) ready_relays_ |= id_bit(st.id());
    });
    auto ready = [](const auto& e) { return e.ready(); };
    return ready_agents_ == wiring_.all_agents && ready_relays_ == wiring_.all_relays && clock_writer_.ready() &&
           std::all_of(measurement_writers_.begin(), measurement_writers_.end(), ready) &&
           std::all_of(command_readers_.begin(), command_readers_.end(), ready) &&
           std::all_of(breaker_command_readers_.begin(), breaker_command_readers_.end(), ready);
  };
  if (!dds::wait_for(all_ready, scenario_.dds.startup_timeout_ns)) {
    const std::string missing = "agents ready mask " + std::to_string(ready_agents_) + " of " +
                                std::to_string(wiring_.all_agents) + ", relays " + std::to_string(ready_relays_) +
                                " of " + std::to_string(wiring_.all_relays) + ", clock readers " +
                                std::to_string(clock_writer_.matched());
    events_.log(0, "startup_failed", missing);
    spdlog::error("start-up failed: {}", missing);
    return false;
  }
  events_.log(0, "run_started", std::to_string(follower_count(scenario_)) + " followers ready");
  return true;
}

void LeaderNode::publish_tick() {
  const Tick k = core_.tick();
  for (const auto& who : watched_processes(scenario_)) {
    if (scenario_.faults.processes.leaves_at(who, k) == ProcessFaultKind::Kill) {
      (void)watch_.poll_lost();  // learn its writer first, so that forget() finds it
      watch_.forget(who);
    }
  }
  publish_clock(wiring_.all_agents, stop_);
}

void LeaderNode::publish_clock(IdMask to_agents, bool aborted) {
  const Tick k = core_.tick();
  // Every agent, in the run or not: one out learns it from its clock.
  const auto& ms = core_.measurements();
  for (std::size_t i = 0; i < ms.size(); ++i) {
    if (!mask_has(to_agents, ms[i].ibr_id)) continue;
    dds::to_msg(ms[i], measurement_msg_);
    dds::clock_to_msg(core_.clock(), aborted, measurement_msg_);
    measurement_writers_[i].publish(measurement_msg_, k, core_.clock().version);
  }
  dds::clock_to_msg(core_.clock(), aborted, clock_msg_);
  clock_writer_.publish(clock_msg_, k, core_.clock().version);
}

void LeaderNode::take_answers() {
  for (auto& r : command_readers_) {
    r.take_all([&](const msg::Command& c, const dds::fdds::SampleInfo&) {
      core_.on_command(c.header().tick(), dds::from_msg(c), c.header().version());
    });
  }
  for (auto& r : breaker_command_readers_) {
    r.take_all([&](const msg::BreakerCommand& c, const dds::fdds::SampleInfo&) {
      core_.on_breaker_command(c.header().tick(), c.breaker_id(), c.close(), c.trip(), c.header().version());
    });
  }
}

int LeaderNode::answers_missing() const {
  return std::popcount(core_.barrier().waiting_agents()) + std::popcount(core_.barrier().waiting_relays());
}

void LeaderNode::drop(ProcessId who, const std::string& reason) {
  // The tick is reopened with the smaller live set: its clock goes out again
  // at a higher version, and every live follower (re)does the tick with it,
  // as if the schedule had taken the process out at this tick.
  if (core_.drop(who, reason)) publish_clock(wiring_.all_agents, false);
}

bool LeaderNode::handle_control_and_liveness() {
  if (dds::stop_requested()) {
    events_.log(core_.tick(), "stopped", "stop signal");
    return false;
  }
  for (const auto& rc : control_.poll()) {
    if (rc.verb() == msg::CONTROL_STOP) {
      events_.log(core_.tick(), "stopped", "stop command: " + rc.reason().to_string());
      return false;
    }
    if (rc.verb() == msg::CONTROL_PROCESS_LOST) {
      drop(ProcessId{static_cast<Role>(rc.target_role()), rc.target_id()}, "launcher: " + rc.reason().to_string());
    }
  }
  for (const auto& p : watch_.poll_lost()) drop(p, "DDS liveliness lost");
  status_reader_.take_all([&](const msg::ProcessStatus& st, const dds::fdds::SampleInfo& info) {
    const ProcessId who{static_cast<Role>(st.role()), st.id()};
    if (st.state() == msg::PROCESS_READY && st.detail() == "rejoin") core_.request_rejoin(who);
    // A follower that failed mid-run (FollowerNode::leave), told by its own writer: another
    // run's or a stray writer must not drop it (docs/protocol.md, "Who may write").
    const auto owner = status_owners_.find(who);
    if (st.state() == msg::PROCESS_FAILED && owner != status_owners_.end() &&
        owner->second.accepts(info.sample_identity.writer_guid())) {
      drop(who, "it left the run: " + st.detail().to_string());
    }
  });
  return true;
}

// A process that joined at this tick may have matched after the tick's clock
// and its measurement went out (a restarted one): send them again while it owes
// its answer.
void LeaderNode::resend_to_joiners() {
  const IdMask agents = core_.joined_agents() & core_.barrier().waiting_agents();
  const IdMask relays = core_.joined_relays() & core_.barrier().waiting_relays();
  if (agents == 0 && relays == 0) return;
  publish_clock(agents, stop_);
}

bool LeaderNode::wait_for_answers() {
  auto t_start = SteadyClock::now();
  const bool realtime = scenario_.time.mode == ClockMode::Realtime;
  const auto deadline = run_start_ + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                         static_cast<double>(scenario_.clock().time_of(core_.tick() + 1)) /
                                         scenario_.time.realtime_scale));
  while (true) {
    const std::uint64_t arrived = answers_.arrived();  // before taking: see ArrivalSignal
    take_answers();
    if (housekeeping_.due()) {
      if (!handle_control_and_liveness()) return false;
      report_progress(false);  // the launcher resumes paused processes by the tick
      if (resend_.due()) resend_to_joiners();
    }
    if (realtime) {
      // Real time: no barrier; use what came in by the deadline.
      if (SteadyClock::now() >= deadline) return true;
      // With every answer in, sleep to the deadline (or the next housekeeping).
      answers_.wait_until(arrived + static_cast<std::uint64_t>(std::max(answers_missing(), 1)),
                          std::min(deadline, SteadyClock::now() + dds::kHousekeepingPeriod));
      continue;
    }
    if (core_.tick_complete()) return true;
    if (SteadyClock::now() - t_start > std::chrono::nanoseconds(scenario_.dds.stall_timeout_ns)) {
      drop_whom_the_stall_is_blamed_on();
      t_start = SteadyClock::now();  // those left waiting get a stall timeout of their own to finish
      continue;
    }
    answers_.wait_until(arrived + static_cast<std::uint64_t>(answers_missing()),
                        SteadyClock::now() + dds::kHousekeepingPeriod);
  }
}

void LeaderNode::drop_whom_the_stall_is_blamed_on() {
  // The reports are the heartbeats housekeeping took last (every 10 ms).
  const auto blamed = blame_stall(core_.tick(), core_.barrier().waiting_agents(), core_.barrier().waiting_relays(),
                                  core_.clock().live_agents, [&](ProcessId p) { return watch_.report_of(p); });
  for (const auto& b : blamed) drop(b.who, b.reason);
}

void LeaderNode::publish_breaker_changes(const std::vector<sim::BreakerChange>& changes) {
  for (const auto& c : changes) {
    msg::BreakerStatus st;
    st.breaker_id(c.breaker_id);
    st.closed(c.closed);
    st.cause(msg::CAUSE_RELAY);
    breaker_status_writer_.publish(st, core_.tick());
  }
}

void LeaderNode::report_progress(bool force) {
  const auto now = SteadyClock::now();
  if (!force && now - last_progress_ < std::chrono::milliseconds(200)) return;
  last_progress_ = now;
  const double wall_s = std::chrono::duration<double>(now - run_start_).count();
  recording::write_progress(args_.out_dir, {core_.tick(), core_.clock().last_tick, scenario_.clock().seconds_of(core_.tick()), wall_s});
}

void LeaderNode::write_timing() const {
  nlohmann::json j;
  j["ticks"] = exchange_.count();
  j["exchange_median_us"] = static_cast<double>(exchange_.quantile(0.5)) * 1e-3;
  j["exchange_p99_us"] = static_cast<double>(exchange_.quantile(0.99)) * 1e-3;
  // Per simulated minute, so a long (soak) run shows whether the exchange drifts.
  nlohmann::json per_minute = nlohmann::json::array();
  for (std::int64_t m : exchange_.window_medians()) per_minute.push_back(static_cast<double>(m) * 1e-3);
  j["exchange_median_us_per_minute"] = per_minute;
  std::ofstream(args_.out_dir + "/plant_timing.json") << j.dump(2) << "\n";
}

int LeaderNode::run() {
  if (!start()) {
    status_.publish(msg::PROCESS_FAILED, "start-up failed");
    return 1;
  }
  run_start_ = SteadyClock::now();
  int code = 0;
  while (true) {
    heartbeat_.set_tick(core_.tick());
    const auto t0 = SteadyClock::now();
    publish_tick();
    // A tick's row is recorded once its live set is final: a drop reopens it.
    if (core_.finished()) {
      recorder_.record(core_.tick());
      break;
    }
    if (!wait_for_answers()) {
      recorder_.record(core_.tick());
      stop_ = true;
      publish_tick();  // tells the followers the run is aborted
      code = 1;
      break;
    }
    exchange_.add(std::chrono::duration_cast<std::chrono::nanoseconds>(SteadyClock::now() - t0).count());
    recorder_.record(core_.tick());  // outside the timed exchange
    if (!scenario_.faults.fault_points.empty())  // `nmg fault DIR short` (recording/short_requests.h)
      for (const OnDemandShort& r : recording::take_short_requests(args_.out_dir)) core_.request_short(r);
    publish_breaker_changes(core_.advance());
    closings_.write(core_.take_closing_records());
    if (waveform_recorder_) waveform_recorder_->record();
    report_progress(false);
  }
  report_progress(true);
  recorder_.flush();
  if (waveform_recorder_) waveform_recorder_->flush();
  write_timing();
  events_.log(core_.tick(), code == 0 ? "run_finished" : "run_incomplete", "");
  status_.publish(code == 0 ? msg::PROCESS_DONE : msg::PROCESS_FAILED, "");
  wait_until_the_final_clock_is_delivered();
  return code;
}

void LeaderNode::wait_until_the_final_clock_is_delivered() {
  // The participant must not go before every follower has the final clock:
  // the relays on the clock topic, the agents in their measurements. Agents
  // out of the run are left out (a dead one would never acknowledge); a dead
  // relay, still matched, makes this last the lease.
  const auto deadline = SteadyClock::now() + std::chrono::nanoseconds(scenario_.dds.lease_ns);
  auto left = [&] {
    return dds::duration_of(std::max<std::int64_t>(
        0, std::chrono::duration_cast<std::chrono::nanoseconds>(deadline - SteadyClock::now()).count()));
  };
  clock_writer_.raw()->wait_for_acknowledgments(left());
  for (std::size_t i = 0; i < scenario_.ibrs.size(); ++i) {
    if (mask_has(core_.clock().live_agents, scenario_.ibrs[i].id)) {
      measurement_writers_[i].raw()->wait_for_acknowledgments(left());
    }
  }
}

}  // namespace nmg::dds
