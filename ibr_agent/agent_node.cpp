#include "agent_node.h"

#include <algorithm>

#include "nmg/dds/conversions.h"
#include "nmg/dds/endpoint_report.h"
#include "nmg/dds/topics.h"
#include "nmg/models/model_factory.h"
#include "nmg/recording/output_files.h"

namespace nmg {

using dds::QosClass;

namespace {
int as_int(std::size_t n) { return static_cast<int>(n); }
}  // namespace

AgentNode::AgentNode(const dds::NodeArgs& args, const Scenario& s)
    : FollowerNode(args, s, ProcessId{Role::Agent, args.id}, ClockSource::OwnInput),
      wiring_(make_wiring(s)),
      link_(make_link_model(s)),
      core_(s, wiring_, link_, args.id, models::make_agent_model(s, args.id), event_sink()),
      measurement_reader_(input_reader<msg::MeasurementPubSubType>(dds::measurement_topic(args.id), {Role::Plant, 0}, 1)),
      command_writer_(ctx_.writer<msg::CommandPubSubType>(dds::command_topic(args.id), QosClass::TickStream, 1)),
      sync_writer_(ctx_.writer<msg::SyncStatusPubSubType>(
          dds::sync_topic(args.id), QosClass::TickStream,
          as_int(wiring_.physical_neighbours(args.id).size() + wiring_.relays_reading(args.id).size()))),
      consensus_writer_(ctx_.writer<msg::ConsensusPubSubType>(dds::consensus_topic(args.id), QosClass::TickStream,
                                                               as_int(wiring_.comm_neighbours(args.id).size()))),
      recorder_(recording::timeseries_path(args.out_dir, self_), core_.logic(), s.clock(), s.record_decimation,
                args.restarted) {
  for (auto j : core_.consensus_sources()) {
    consensus_readers_.push_back(input_reader<msg::ConsensusPubSubType>(dds::consensus_topic(j), {Role::Agent, j}, 1));
  }
  for (auto j : core_.sync_sources()) {
    sync_readers_.push_back(input_reader<msg::SyncStatusPubSubType>(dds::sync_topic(j), {Role::Agent, j}, 1));
  }
}

bool AgentNode::endpoints_ready() const {
  auto ready = [](const auto& e) { return e.ready(); };
  return measurement_reader_.ready() && command_writer_.ready() && sync_writer_.ready() && consensus_writer_.ready() &&
         std::all_of(consensus_readers_.begin(), consensus_readers_.end(), ready) &&
         std::all_of(sync_readers_.begin(), sync_readers_.end(), ready);
}

std::string AgentNode::unmatched_endpoints() const {
  return dds::unmatched_report(measurement_reader_, command_writer_, sync_writer_, consensus_writer_,
                               consensus_readers_, sync_readers_);
}

void AgentNode::drain_inputs() {
  measurement_reader_.take_all([&](const msg::Measurement& m, const dds::fdds::SampleInfo&) {
    measurements_[m.header().tick()] = dds::from_msg(m);
    clock_arrived(dds::clock_from_msg(m));  // the measurement carries the tick's clock
  });
  // They come also for ticks this agent is out of the run, which it skips.
  measurements_.erase(measurements_.begin(), measurements_.lower_bound(next_tick()));
  for (auto& r : consensus_readers_) {
    r.take_all([&](const msg::Consensus& c, const dds::fdds::SampleInfo&) {
      core_.on_consensus(c.header().tick(), dds::from_msg(c), c.header().version());
    });
  }
  for (auto& r : sync_readers_) {
    r.take_all([&](const msg::SyncStatus& c, const dds::fdds::SampleInfo&) {
      core_.on_sync(c.header().tick(), dds::from_msg(c), c.header().version());
    });
  }
}

bool AgentNode::try_handle(const sim::ClockData& clock) {
  auto m = measurements_.find(clock.tick);
  // Real time: no waiting for neighbours; whatever the link let through is used.
  const bool realtime = scenario_.time.mode == ClockMode::Realtime;
  if (m == measurements_.end() || (!realtime && !core_.ready(clock))) return false;
  core_.save();  // the plant may reopen the tick: undo_tick()
  handled_measurement_ = m->second;
  const sim::AgentPublish pub = core_.handle(clock, m->second);
  measurements_.erase(measurements_.begin(), std::next(m));
  // The command goes last: once the plant has it, this tick's sync and
  // consensus samples are already written, which the next tick relies on.
  // All carry the clock's version: a redo's supersede them.
  dds::to_msg(pub.sync, sync_msg_);
  sync_writer_.publish(sync_msg_, clock.tick, clock.version);
  if (pub.consensus && !test_hooks_.has(TestHooks::Kind::LoseConsensus, self_, clock.tick)) {
    dds::to_msg(*pub.consensus, consensus_msg_);
    consensus_writer_.publish(consensus_msg_, clock.tick, clock.version);
  }
  dds::to_msg(pub.command, command_msg_);
  command_writer_.publish(command_msg_, clock.tick, clock.version);
  return true;
}

// The logic's state stays that of tick k until the next tick is handled.
void AgentNode::tick_settled(Tick k) {
  recorder_.record(k);
  core_.settle();
}

void AgentNode::undo_tick(Tick k) {
  core_.restore();
  measurements_.emplace(k, handled_measurement_);
}

void AgentNode::finish() { recorder_.flush(); }

}  // namespace nmg
