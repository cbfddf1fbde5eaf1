// A stray writer for the "Who may write" test (docs/protocol.md): joins a
// run's DDS domain with Fast DDS's own GUID prefix, reads nmg/clock and
// answers every tick on nmg/command/<ibr> as if it were agent <ibr>, with the
// given omega and voltage references. Runs until SIGTERM/SIGINT.
//   intruder DOMAIN IBR OMEGA_RAD_S V_PEAK_V
// Prints "wrote N" (forged commands written) on exit.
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

#include "nmgPubSubTypes.h"

namespace fdds = eprosima::fastdds::dds;

namespace {
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: intruder DOMAIN IBR OMEGA_RAD_S V_PEAK_V\n");
    return 2;
  }
  const int domain = std::atoi(argv[1]);
  const auto ibr = static_cast<unsigned short>(std::atoi(argv[2]));
  const double omega = std::atof(argv[3]), v_peak = std::atof(argv[4]);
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
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = factory->create_participant(domain, q, nullptr, fdds::StatusMask::none());
  if (!p) return 1;
  fdds::TypeSupport clock_type(new nmg::msg::ClockPubSubType());
  fdds::TypeSupport command_type(new nmg::msg::CommandPubSubType());
  clock_type.register_type(p);
  command_type.register_type(p);
  fdds::Topic* clock_topic = p->create_topic("nmg/clock", clock_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* command_topic =
      p->create_topic("nmg/command/" + std::to_string(ibr), command_type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::DataReaderQos rq = fdds::DATAREADER_QOS_DEFAULT;
  rq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  fdds::DataReader* clock_reader = p->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT)->create_datareader(clock_topic, rq);
  fdds::DataWriterQos wq = fdds::DATAWRITER_QOS_DEFAULT;
  wq.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wq.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
  fdds::DataWriter* writer = p->create_publisher(fdds::PUBLISHER_QOS_DEFAULT)->create_datawriter(command_topic, wq);
  if (!clock_reader || !writer) return 1;

  long written = 0;
  unsigned long long seq = 0;
  nmg::msg::Clock clock;
  nmg::msg::Command forged;
  fdds::SampleInfo info;
  while (!g_stop) {
    bool any = false;
    while (clock_reader->take_next_sample(&clock, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      any = true;
      forged.header().sender_role(nmg::msg::ROLE_AGENT);
      forged.header().sender_id(ibr);
      forged.header().seq(++seq);
      forged.header().tick(clock.header().tick());
      forged.header().sim_time_ns(clock.header().sim_time_ns());
      forged.ibr_id(ibr);
      forged.omega_rad_s(omega);
      forged.v_peak_v(v_peak);
      forged.delta_rad(0.0);
      if (writer->write(&forged)) ++written;
    }
    if (!any) std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  p->delete_contained_entities();
  factory->delete_participant(p);
  std::printf("wrote %ld\n", written);
  return 0;
}
