#include "relay_node.h"

#include <algorithm>

#include "nmg/dds/conversions.h"
#include "nmg/dds/endpoint_report.h"
#include "nmg/dds/topics.h"
#include "nmg/models/model_factory.h"
#include "nmg/recording/output_files.h"

namespace nmg {

using dds::QosClass;

RelayNode::RelayNode(const dds::NodeArgs& args, const Scenario& s)
    : FollowerNode(args, s, ProcessId{Role::Relay, args.id}, ClockSource::ClockTopic),
      wiring_(make_wiring(s)),
      link_(make_link_model(s)),
      core_(s, wiring_, link_, args.id, models::make_relay_model(s, args.id), event_sink()),
      command_writer_(ctx_.writer<msg::BreakerCommandPubSubType>(dds::breaker_command_topic(args.id),
                                                                  QosClass::TickStream, 1)),
      recorder_(recording::timeseries_path(args.out_dir, self_), core_.logic(), s.clock(), s.record_decimation,
                args.restarted) {
  for (auto j : core_.sources()) {
    sync_readers_.push_back(input_reader<msg::SyncStatusPubSubType>(dds::sync_topic(j), {Role::Agent, j}, 1));
  }
  command_msg_.breaker_id(args.id);
}

bool RelayNode::endpoints_ready() const {
  return command_writer_.ready() &&
         std::all_of(sync_readers_.begin(), sync_readers_.end(), [](const auto& r) { return r.ready(); });
}

std::string RelayNode::unmatched_endpoints() const {
  return dds::unmatched_report(command_writer_, sync_readers_);
}

void RelayNode::drain_inputs() {
  for (auto& r : sync_readers_) {
    r.take_all([&](const msg::SyncStatus& m, const dds::fdds::SampleInfo&) {
      core_.on_sync(m.header().tick(), dds::from_msg(m), m.header().version());
    });
  }
}

bool RelayNode::try_handle(const sim::ClockData& clock) {
  if (scenario_.time.mode == ClockMode::Lockstep && !core_.ready(clock)) return false;
  core_.save();  // the plant may reopen the tick: undo_tick()
  const sim::BreakerDecision d = core_.handle(clock);
  command_msg_.close(d.close);
  command_msg_.trip(d.trip);
  command_writer_.publish(command_msg_, clock.tick, clock.version);
  return true;
}

// The logic's state stays that of tick k until the next tick is handled.
void RelayNode::tick_settled(Tick k) {
  recorder_.record(k);
  core_.settle();
}

void RelayNode::finish() { recorder_.flush(); }

}  // namespace nmg
