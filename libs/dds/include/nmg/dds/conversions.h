#pragma once
// Between the generated IDL types and the plain structs the logic works on.
#include "nmg.h"
#include "nmg/sim/sample_data.h"

namespace nmg::dds {

sim::ClockData from_msg(const msg::Clock& m);
void to_msg(const sim::ClockData& d, bool aborted, msg::Clock& m);

sim::MeasurementData from_msg(const msg::Measurement& m);
void to_msg(const sim::MeasurementData& d, msg::Measurement& m);

sim::CommandData from_msg(const msg::Command& m);
void to_msg(const sim::CommandData& d, msg::Command& m);

sim::ConsensusData from_msg(const msg::Consensus& m);
void to_msg(const sim::ConsensusData& d, msg::Consensus& m);

sim::SyncData from_msg(const msg::SyncStatus& m);
void to_msg(const sim::SyncData& d, msg::SyncStatus& m);

}  // namespace nmg::dds
