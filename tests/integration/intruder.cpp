// A stray participant for the "Who may write" and "Secure runs" tests
// (docs/protocol.md, docs/security.md): joins a run's DDS domain with Fast
// DDS's own GUID prefix and, as if it were agent <ibr>:
//   command   reads nmg/clock and answers every tick on nmg/command/<ibr>
//             with the given omega and voltage references;
//   consensus reads nmg/measurement/<ibr> and writes a marker Omega (omega
//             as omega_secondary_rad_s) on nmg/consensus/<ibr> every ms;
//   listen    only reads nmg/measurement/<ibr>.
//   status    reads nmg/measurement/<ibr> and says, every 10 ms on the shared
//             nmg/process_status, that agent <ibr> failed (PROCESS_FAILED).
// With a security folder and a name it authenticates with that identity
// (participant_security.h), else it joins unauthenticated.
//   intruder DOMAIN IBR OMEGA_RAD_S V_PEAK_V [command|consensus|listen [SECURITY_DIR NAME]]
// Runs until SIGTERM/SIGINT; prints "wrote N matched W read R": samples
// written, readers its writer matched, writers its reader matched (1 if it
// ever matched the run's writer: the run authenticated and admitted it).
// Exit 1 if the participant or an endpoint cannot be created.
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "nmg/dds/participant_security.h"
#include "nmgPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }

nmg::ProcessId process_named(const std::string& name) {
  if (name == "plant") return {nmg::Role::Plant, 0};
  if (name == "launcher") return {nmg::Role::Launcher, 0};
  const bool agent = name.rfind("agent", 0) == 0;
  return {agent ? nmg::Role::Agent : nmg::Role::Relay,
          static_cast<std::uint16_t>(std::atoi(name.c_str() + (agent ? 5 : 5)))};
}

template <class PubSubType>
fdds::Topic* topic(fdds::DomainParticipant* p, const std::string& name) {
  fdds::TypeSupport type(new PubSubType());
  type.register_type(p);
  return p->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6 && argc != 8) {
    std::fprintf(stderr, "usage: intruder DOMAIN IBR OMEGA_RAD_S V_PEAK_V [command|consensus|listen|status [SECURITY_DIR NAME]]\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const auto ibr = static_cast<unsigned short>(std::atoi(argv[2]));
  const double omega = std::atof(argv[3]), v_peak = std::atof(argv[4]);
  const std::string mode = argc > 5 ? argv[5] : "command";
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);

  // UDP on loopback, probing the run's participant ids (its participants use
  // unicast discovery only); a participant id of its own, out of the run's.
  fdds::DomainParticipantQos q = fdds::PARTICIPANT_QOS_DEFAULT;
  q.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  udp->maxInitialPeersRange = 40;
  q.transport().user_transports.push_back(udp);
  eprosima::fastrtps::rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  q.wire_protocol().builtin.initialPeersList.push_back(peer);
  q.wire_protocol().builtin.avoid_builtin_multicast = true;
  q.wire_protocol().participant_id = 110;
  q.wire_protocol().builtin.discovery_config.initial_announcements.count = 5;
  if (argc == 8) nmg::dds::add_security_properties(q, nmg::dds::security_files(argv[6], process_named(argv[7])));
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = factory->create_participant(domain, q, nullptr, fdds::StatusMask::none());
  if (!p) return 1;
  const std::string n = std::to_string(ibr);
  const bool commands = mode == "command";
  fdds::Topic* in_topic = commands ? topic<nmg::msg::ClockPubSubType>(p, "nmg/clock")
                                   : topic<nmg::msg::MeasurementPubSubType>(p, "nmg/measurement/" + n);
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DataReader* reader = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(in_topic, rq);
  fdds::DataWriter* writer = nullptr;
  const bool status = mode == "status";
  if (status) {
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    wq.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;  // the run's readers of it are (qos.cpp, State)
    writer = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)
                 ->create_datawriter(topic<nmg::msg::ProcessStatusPubSubType>(p, "nmg/process_status"), wq);
    if (!writer) return 1;
  } else if (mode != "listen") {
    fdds::Topic* out_topic = commands ? topic<nmg::msg::CommandPubSubType>(p, "nmg/command/" + n)
                                      : topic<nmg::msg::ConsensusPubSubType>(p, "nmg/consensus/" + n);
    fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
    wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    writer = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(out_topic, wq);
    if (!writer) return 1;
  }
  if (!reader) return 1;

  long written = 0;
  unsigned long long seq = 0, tick = 0;
  nmg::msg::Clock clock;
  nmg::msg::Measurement measurement;
  nmg::msg::Command forged;
  nmg::msg::Consensus marker;
  fdds::SampleInfo info;
  auto stamp = [&](nmg::msg::SampleHeader& h) {
    h.sender_role(nmg::msg::ROLE_AGENT);
    h.sender_id(ibr);
    h.seq(++seq);
    h.tick(tick);
  };
  while (!g_stop) {
    bool any = false;
    if (commands) {
      while (reader->take_next_sample(&clock, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        any = true;
        tick = clock.header().tick();
        stamp(forged.header());
        forged.header().sim_time_ns(clock.header().sim_time_ns());
        forged.ibr_id(ibr);
        forged.omega_rad_s(omega);
        forged.v_peak_v(v_peak);
        forged.delta_rad(0.0);
        if (writer->write(&forged)) ++written;
      }
    } else {
      while (reader->take_next_sample(&measurement, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data) tick = measurement.header().tick();
      }
      if (status) {
        nmg::msg::ProcessStatus failed;
        failed.role(nmg::msg::ROLE_AGENT);
        failed.id(ibr);
        failed.state(nmg::msg::PROCESS_FAILED);
        failed.detail("forged");
        if (writer->write(&failed)) ++written;
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
        continue;
      }
      if (writer) {
        stamp(marker.header());
        marker.ibr_id(ibr);
        marker.omega_secondary_rad_s(omega);
        marker.omega_rad_s(omega);
        if (writer->write(&marker)) ++written;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
      continue;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  fdds::PublicationMatchedStatus pub{};
  fdds::SubscriptionMatchedStatus sub{};
  if (writer) writer->get_publication_matched_status(pub);
  reader->get_subscription_matched_status(sub);
  p->delete_contained_entities();
  factory->delete_participant(p);
  std::printf("wrote %ld matched %d read %d\n", written, pub.total_count, sub.total_count);
  return 0;
}
