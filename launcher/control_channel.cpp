#include "control_channel.h"

#include "nmg/dds/topics.h"
#include "nmg/scenario/wiring.h"

namespace nmg::launcher {

namespace {
DdsConfig udp_only(DdsConfig cfg) {
  cfg.transport = "udp";
  cfg.data_sharing = false;
  cfg.profiles_xml.clear();
  return cfg;
}
}  // namespace

ControlChannel::ControlChannel(int domain_id, const Scenario& s, std::optional<dds::SecurityFiles> security,
                               std::optional<dds::HostNetwork> host)
    : ctx_(dds::ParticipantSpec{domain_id, ProcessId{Role::Launcher, 0}, 0, make_wiring(s).discovery_range(), 1,
                                   std::nullopt, std::move(security), std::move(host)},
           udp_only(s.dds)),
      heartbeat_(ctx_),
      writer_(ctx_.writer<msg::RunControlPubSubType>(dds::kRunControlTopic, dds::QosClass::State, 0)) {}

void ControlChannel::send(msg::ControlVerb verb, ProcessId target, const std::string& reason) {
  msg::RunControl rc;
  rc.verb(verb);
  rc.target_role(static_cast<msg::Role>(target.role));
  rc.target_id(target.id);
  rc.reason(reason.substr(0, 255));
  writer_.publish(rc, 0);
}

void ControlChannel::process_lost(ProcessId who, const std::string& reason) {
  send(msg::CONTROL_PROCESS_LOST, who, reason);
}

void ControlChannel::stop(const std::string& reason) { send(msg::CONTROL_STOP, ProcessId{}, reason); }

}  // namespace nmg::launcher
