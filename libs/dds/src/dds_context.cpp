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
  q.wire_protocol().builtin.avoid_builtin_multicast = true;
  q.wire_protocol().builtin.discovery_config.leaseDuration = duration_of(cfg.participant_lease_ns);
  q.wire_protocol().builtin.discovery_config.leaseDuration_announcementperiod =
      duration_of(cfg.participant_lease_ns / 4);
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
  fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
  if (!cfg.profiles_xml.empty()) {
    if (factory->load_XML_profiles_file(cfg.profiles_xml) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot load Fast DDS profiles " + cfg.profiles_xml);
    }
    if (factory->get_participant_qos_from_profile("nmg_participant", q) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(cfg.profiles_xml + " has no participant profile named 'nmg_participant'");
    }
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

void DdsContext::check(const void* entity, const char* what, const std::string& topic) const {
  if (!entity) throw std::runtime_error(std::string("cannot create DDS ") + what + " on " + topic);
}

}  // namespace nmg::dds
