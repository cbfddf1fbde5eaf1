#include "nmg/dds/dds_context.h"

#include "nmg/dds/duration.h"

#include <cstdlib>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>

namespace nmg::dds {

namespace {

namespace rtps = eprosima::fastdds::rtps;


// With wire faults packets are really lost (docs/deployment.md). A reliable
// reader learns of a lost sample from the writer's next heartbeat: the one
// sent along with the sample is lost with it, and in lockstep no next sample
// comes before the answer to this one, so Fast DDS's periodic 3 s stalled the
// run (measured, 10 % loss on one host: 88 ticks in 150 s). 20 ms is about
// two ticks of 11.1 ms. The NACK suppression of TickStream (qos.cpp) would
// hold each resend back 200 ms, so it goes too. Both cost time without loss
// (measured: exchange median 4.4-5.1 ms without, 5.9-6.5 ms with, on a loaded
// machine), hence only in runs with wire faults.
constexpr std::int64_t kLossyHostHeartbeatNs = 20'000'000;

void set_discovery_timing(fdds::DomainParticipantQos& q, const DdsConfig& cfg) {
  q.wire_protocol().builtin.avoid_builtin_multicast = true;
  q.wire_protocol().builtin.discovery_config.leaseDuration = duration_of(cfg.participant_lease_ns);
  q.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      duration_of(cfg.participant_lease_ns / 4);
}

// Transports as configured: shared memory (optional) and UDP restricted to
// loopback, which is always on because the launcher uses only UDP. A run
// lives on one host; other hosts come through XML profiles.
void set_transports(fdds::DomainParticipantQos& q, const DdsConfig& cfg, int discovery_range) {
  q.transport().use_builtin_transports = false;
  if (cfg.transport == "shm+udp") {
    q.transport().user_transports.push_back(std::make_shared<rtps::SharedMemTransportDescriptor>());
  }
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  // Unicast discovery probes exactly the run's participant ids (the default
  // of 4 leaves participants of a 15-process run undiscovered).
  udp->maxInitialPeersRange = static_cast<uint32_t>(discovery_range);
  q.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  q.wire_protocol().builtin.initialPeersList.push_back(peer);
  set_discovery_timing(q, cfg);
}

// On a test host (docs/deployment.md): one UDPv4 transport on the host's own
// address and nothing else, since the namespaces share /dev/shm and shared
// memory would bypass the wire. Every peer locator names its port, so no
// maxInitialPeersRange expansion is involved.
void set_host_transport(fdds::DomainParticipantQos& q, const DdsConfig& cfg, const HostNetwork& host) {
  q.transport().use_builtin_transports = false;
  auto udp = std::make_shared<rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back(host.address);
  q.transport().user_transports.push_back(udp);
  for (const std::string& p : host.peers) {
    const auto colon = p.rfind(':');
    eprosima::fastrtps::rtps::Locator_t peer;
    if (colon == std::string::npos || !eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, p.substr(0, colon))) {
      throw std::runtime_error("peer locator '" + p + "' is not IPv4-address:port");
    }
    peer.port = static_cast<uint32_t>(std::stoul(p.substr(colon + 1)));
    q.wire_protocol().builtin.initialPeersList.push_back(peer);
  }
  set_discovery_timing(q, cfg);
}

}  // namespace

DdsContext::DdsContext(const ParticipantSpec& spec, const DdsConfig& cfg)
    : domain_id_(spec.domain_id),
      cfg_(cfg),
      self_(spec.self),
      period_ns_(spec.control_period_ns),
      run_token_(spec.run_token),
      secure_(spec.security.has_value()) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  // NMG_DDS_LOG=warning|info shows Fast DDS's own diagnostics in the process logs.
  if (const char* level = std::getenv("NMG_DDS_LOG")) {
    fdds::Log::SetVerbosity(std::string(level) == "info" ? fdds::Log::Kind::Info : fdds::Log::Kind::Warning);
  }
  if (spec.security) {
    // Fast DDS cannot combine data-sharing with security. Nor, here, the
    // shared-memory transport: with it, 15 secure processes on a loaded 2-core
    // machine never finished exchanging their crypto keys ("No key material
    // yet", start-up timeout, 4 runs of 5); over UDP on loopback they did.
    cfg_.data_sharing = false;
    cfg_.transport = "udp";
  }
  if (spec.host) {
    quick_recovery_ = spec.host->lossy;
    if (!cfg.profiles_xml.empty()) throw std::runtime_error("a test host's participant takes no dds.profiles_xml");
    cfg_.data_sharing = false;
    cfg_.transport = "udp";
  }
  fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
  if (!cfg.profiles_xml.empty()) {
    if (factory->load_XML_profiles_file(cfg.profiles_xml) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load Fast DDS profiles " + cfg.profiles_xml);
    }
    if (factory->get_participant_qos_from_profile("nmg_participant", q) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(cfg.profiles_xml + " has no participant profile named 'nmg_participant'");
    }
  } else if (spec.host) {
    set_host_transport(q, cfg_, *spec.host);
  } else {
    set_transports(q, cfg_, spec.discovery_range);
  }
  if (spec.security) {
    check_security_files(*spec.security);
    add_security_properties(q, *spec.security);
  }
  q.wire_protocol().participant_id = spec.participant_id;
  if (run_token_) q.wire_protocol().prefix = run_prefix(*run_token_, self_, spec.participant_id);
  q.name(to_string(self_));
  q.wire_protocol().builtin.discovery_config.initial_announcements.count = 5;
  participant_ = factory->create_participant(domain_id_, q, nullptr, fdds::StatusMask::none());
  if (!participant_) {
    throw std::runtime_error("cannot create DDS participant on domain " + std::to_string(domain_id_) +
                             (secure_ ? " (security: its certificate, key or permissions refused; NMG_DDS_LOG=warning "
                                        "shows Fast DDS's reason)"
                                      : ""));
  }
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create DDS publisher/subscriber");
}

DdsContext::~DdsContext() {
  if (!participant_) return;
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::DataWriterQos DdsContext::writer_qos_here(QosClass c) const {
  fdds::DataWriterQos q = writer_qos(c, cfg_);
  if (quick_recovery_) {
    q.reliable_writer_qos().times.heartbeatPeriod = duration_of(kLossyHostHeartbeatNs);
    q.reliable_writer_qos().times.nackSupressionDuration = duration_of(0);
  }
  return q;
}

void DdsContext::check(const void* entity, const char* what, const std::string& topic) const {
  if (!entity) throw std::runtime_error(std::string("cannot create DDS ") + what + " on " + topic);
}

}  // namespace nmg::dds
