#pragma once
// The IBR agent process: follows the plant's clock, reads its measurement
// and its neighbours' consensus and sync samples, runs its AgentCore and
// publishes command, sync status and (every T_com) consensus.
#include <map>
#include <memory>
#include <vector>

#include "nmg/dds/follower_node.h"
#include "nmg/sim/agent_core.h"
#include "nmg/recording/csv_recorder.h"
#include "nmgPubSubTypes.h"

namespace nmg {

class AgentNode : public dds::FollowerNode {
 public:
  AgentNode(const dds::NodeArgs& args, const Scenario& s);

 private:
  bool endpoints_ready() const override;
  std::string unmatched_endpoints() const override;
  void drain_inputs() override;
  bool try_handle(const sim::ClockData& clock) override;
  void tick_settled(Tick k) override;
  void undo_tick(Tick k) override;
  IdMask missing_senders(const sim::ClockData& clock) const override { return core_.missing_senders(clock); }
  void finish() override;

  Wiring wiring_;
  LinkModel link_;
  sim::AgentCore core_;
  dds::Reader<msg::Measurement> measurement_reader_;
  std::vector<dds::Reader<msg::Consensus>> consensus_readers_;
  std::vector<dds::Reader<msg::SyncStatus>> sync_readers_;
  dds::Writer<msg::Command> command_writer_;
  dds::Writer<msg::SyncStatus> sync_writer_;
  dds::Writer<msg::Consensus> consensus_writer_;
  std::map<Tick, nmg::MeasurementData> measurements_;
  nmg::MeasurementData handled_measurement_;  // of the tick handled last: a redo needs it again
  recording::CsvRecorder recorder_;
  msg::Command command_msg_;
  msg::SyncStatus sync_msg_;
  msg::Consensus consensus_msg_;
};

}  // namespace nmg
