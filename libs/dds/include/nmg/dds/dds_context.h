#pragma once
// One participant per process with its publisher, subscriber and topics;
// deleting it (destructor) removes its shared-memory files.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "nmg/dds/endpoints.h"
#include "nmg/dds/participant_security.h"
#include "nmg/dds/qos.h"

namespace nmg::dds {

// A participant on a test host (docs/deployment.md): UDPv4 on `address`
// alone, discovery by unicast to `peers` ("a.b.c.d:port", every participant
// port of the run's hosts). `lossy`: the run drops packets on the wire
// (wire faults), so reliable writers recover lost samples quickly.
struct HostNetwork {
  std::string address;
  std::vector<std::string> peers;
  bool lossy = false;
};

// Who a participant is within its run.
struct ParticipantSpec {
  int domain_id = 0;
  ProcessId self;
  int participant_id = -1;     // Wiring::participant_index
  int discovery_range = 0;     // Wiring::discovery_range: the participant ids unicast discovery probes
  std::int64_t control_period_ns = 1;
  // From the launcher: the participant's GUID prefix is run_prefix(token, ...)
  // and readers can tell the owners' writers (writer_owner.h). Without it
  // Fast DDS picks the prefix and every writer counts.
  std::optional<RunToken> run_token;
  // A secure run's files (docs/security.md); none: a plain participant.
  std::optional<SecurityFiles> security;
  std::optional<HostNetwork> host;  // none: this host only, over loopback (and shared memory)
};

class DdsContext {
 public:
  DdsContext(const ParticipantSpec& spec, const DdsConfig& cfg);
  ~DdsContext();
  DdsContext(const DdsContext&) = delete;
  DdsContext& operator=(const DdsContext&) = delete;

  template <class PubSubType>
  Writer<typename PubSubType::type> writer(const std::string& topic, QosClass c, int expected_readers) {
    fdds::DataWriter* w = publisher_->create_datawriter(topic_of<PubSubType>(topic), writer_qos_here(c));
    check(w, "writer", topic);
    return Writer<typename PubSubType::type>(w, self_, expected_readers, period_ns_);
  }

  template <class PubSubType>
  Reader<typename PubSubType::type> reader(const std::string& topic, QosClass c, int expected_writers,
                                           fdds::DataReaderListener* listener = nullptr,
                                           fdds::StatusMask mask = fdds::StatusMask::none()) {
    fdds::DataReader* r = subscriber_->create_datareader(topic_of<PubSubType>(topic), reader_qos(c, cfg_), listener, mask);
    check(r, "reader", topic);
    return Reader<typename PubSubType::type>(r, expected_writers);
  }

  // What a reader of a topic written by `owner` takes: only the owner's
  // writer when the run has a token, else every writer. Foreign writers are
  // told to `sink`. In a secure run access control lets only the owner's
  // identity write the topic at all, and PKI-DH replaces the GUID prefix by
  // one derived from the certificate, so the prefix check is left out.
  OwnerCheck owner_check(ProcessId owner, const std::string& topic, ForeignWriterSink sink) const {
    if (!run_token_ || secure_) return OwnerCheck();
    return OwnerCheck(run_prefix(*run_token_, owner, 0), topic, std::move(sink));
  }

  ProcessId self() const { return self_; }
  const DdsConfig& config() const { return cfg_; }

 private:
  template <class PubSubType>
  fdds::Topic* topic_of(const std::string& name) {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    fdds::TypeSupport type(new PubSubType());
    type.register_type(participant_);
    fdds::Topic* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
    check(t, "topic", name);
    topics_[name] = t;
    return t;
  }
  void check(const void* entity, const char* what, const std::string& topic) const;
  // writer_qos(c, cfg_), with quick loss recovery on a lossy test host.
  fdds::DataWriterQos writer_qos_here(QosClass c) const;

  int domain_id_;
  DdsConfig cfg_;
  ProcessId self_;
  std::int64_t period_ns_;
  std::optional<RunToken> run_token_;
  bool secure_ = false;
  bool quick_recovery_ = false;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, fdds::Topic*> topics_;
};

}  // namespace nmg::dds
