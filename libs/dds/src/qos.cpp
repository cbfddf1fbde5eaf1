#include "nmg/dds/qos.h"

#include <cstdint>

#include "nmg/dds/duration.h"

namespace nmg::dds {

namespace fdds = eprosima::fastdds::dds;

namespace {

// A live peer is at most a couple of ticks behind in lockstep; 64 leaves
// room for consensus samples held back by latency without blocking a writer.
constexpr int kTickStreamDepth = 64;
constexpr int kStateDepth = 16;
// Fast DDS re-arms a reliable writer's per-reader NACK-suppression timer on
// every write; with the default of 0 it has always fired by the next write, so
// each write wakes the event thread (measured: 107 -> 83 context switches per
// tick in the 15-process run; 200 ms instead of 50: another wake-up per tick
// fewer). While armed it only delays the resend of a NACKed sample, which
// same-host transports practically never lose, and a resend waits for the
// reader's NACK, answering a heartbeat, every 3 s anyway.
constexpr std::int64_t kNackSuppressionNs = 200'000'000;
// Keyed topics hold one instance per process (Fast DDS's default limit is
// 10 instances: a 15-process run would lose samples past the tenth).
constexpr int kMaxInstances = 256;


template <class Q>
void keyed_limits(Q& q, int depth) {
  q.resource_limits().max_instances = kMaxInstances;
  q.resource_limits().max_samples_per_instance = depth;
  q.resource_limits().max_samples = kMaxInstances * depth;
}

template <class Q>
void common(Q& q, QosClass c, const DdsConfig& cfg) {
  q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  switch (c) {
    case QosClass::TickStream:
      q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      q.history().depth = kTickStreamDepth;
      if (cfg.data_sharing) q.data_sharing().automatic();
      else q.data_sharing().off();
      break;
    case QosClass::State:
      q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
      q.history().depth = kStateDepth;
      keyed_limits(q, kStateDepth);
      q.data_sharing().off();
      break;
    case QosClass::Heartbeat:
      q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
      q.history().depth = 1;
      keyed_limits(q, 1);
      q.data_sharing().off();
      q.liveliness().kind = fdds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
      q.liveliness().lease_duration = duration_of(cfg.lease_ns);
      break;
  }
}

}  // namespace

fdds::DataWriterQos writer_qos(QosClass c, const DdsConfig& cfg) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  common(q, c, cfg);
  if (c == QosClass::Heartbeat) q.liveliness().announcement_period = duration_of(cfg.heartbeat_ns);
  if (c == QosClass::TickStream) q.reliable_writer_qos().times.nackSupressionDuration = duration_of(kNackSuppressionNs);
  return q;
}

fdds::DataReaderQos reader_qos(QosClass c, const DdsConfig& cfg) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  common(q, c, cfg);
  return q;
}

}  // namespace nmg::dds
