#pragma once
// QoS per topic class, set on both sides explicitly (Fast DDS 2.9 defaults
// differ between writers and readers).
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "nmg/scenario/scenario.h"

namespace nmg::dds {

enum class QosClass {
  // Lockstep streams (clock, measurement, command, consensus, sync, breaker
  // command): reliable, volatile, keep-last deep enough for the in-flight
  // ticks; data-sharing when configured (unkeyed types only).
  TickStream,
  // Latest state per instance for late joiners (breaker status, process status, run control).
  State,
  // Heartbeats: MANUAL_BY_TOPIC liveliness with the configured lease.
  Heartbeat,
};

eprosima::fastdds::dds::DataWriterQos writer_qos(QosClass c, const DdsConfig& cfg);
eprosima::fastdds::dds::DataReaderQos reader_qos(QosClass c, const DdsConfig& cfg);

}  // namespace nmg::dds
