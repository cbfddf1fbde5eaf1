#pragma once
// The breaker relay process: follows the plant's clock, reads the sync
// status of the IBRs on its breaker's two sides through the link model, and
// answers each tick with its close decision.
#include <vector>

#include "nmg/dds/follower_node.h"
#include "nmg/recording/csv_recorder.h"
#include "nmg/sim/relay_core.h"
#include "nmgPubSubTypes.h"

namespace nmg {

class RelayNode : public dds::FollowerNode {
 public:
  RelayNode(const dds::NodeArgs& args, const Scenario& s);

 private:
  bool endpoints_ready() const override;
  std::string unmatched_endpoints() const override;
  void drain_inputs() override;
  bool try_handle(const sim::ClockData& clock) override;
  void tick_settled(Tick k) override;
  void undo_tick(Tick) override { core_.restore(); }
  IdMask missing_senders(const sim::ClockData& clock) const override { return core_.missing_senders(clock); }
  void finish() override;

  Wiring wiring_;
  LinkModel link_;
  sim::RelayCore core_;
  std::vector<dds::Reader<msg::SyncStatus>> sync_readers_;
  dds::Writer<msg::BreakerCommand> command_writer_;
  recording::CsvRecorder recorder_;
  msg::BreakerCommand command_msg_;
};

}  // namespace nmg
