#pragma once
// Topic names. Per-sender topics carry one writer each, so samples from a
// sender arrive in order and data-sharing can carry them (unkeyed types).
#include <cstdint>
#include <string>

#include "nmg/core/process_id.h"

namespace nmg::dds {

inline const std::string kClockTopic = "nmg/clock";
inline const std::string kBreakerStatusTopic = "nmg/breaker_status";
inline const std::string kRunControlTopic = "nmg/run_control";
inline const std::string kProcessStatusTopic = "nmg/process_status";
// Heartbeats of the plant, watched by every follower, and of everyone else,
// watched by the plant: one topic for all made each process receive every
// other's heartbeats (15 x 14 deliveries per period instead of 27).
inline const std::string kPlantHeartbeatTopic = "nmg/heartbeat/plant";
inline const std::string kHeartbeatTopic = "nmg/heartbeat";
inline const std::string& heartbeat_topic(Role sender) {
  return sender == Role::Plant ? kPlantHeartbeatTopic : kHeartbeatTopic;
}

inline std::string measurement_topic(std::uint16_t ibr) { return "nmg/measurement/" + std::to_string(ibr); }
inline std::string command_topic(std::uint16_t ibr) { return "nmg/command/" + std::to_string(ibr); }
inline std::string consensus_topic(std::uint16_t ibr) { return "nmg/consensus/" + std::to_string(ibr); }
inline std::string sync_topic(std::uint16_t ibr) { return "nmg/sync/" + std::to_string(ibr); }
inline std::string breaker_command_topic(std::uint16_t brk) { return "nmg/breaker_command/" + std::to_string(brk); }

}  // namespace nmg::dds
