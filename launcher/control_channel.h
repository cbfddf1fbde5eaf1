#pragma once
// The launcher's DDS side: its heartbeat, the run-control commands it sends
// (a process lost, stop), and the process states it hears. UDP only, so
// that a killed launcher leaves no shared memory behind.
#include <optional>
#include <string>

#include "nmg/dds/liveness.h"
#include "nmg/dds/node_runtime.h"

namespace nmg::launcher {

class ControlChannel {
 public:
  // `security`: the launcher's own identity and permissions in a secure run;
  // `host`: its address on the test hosts' bridge (docs/deployment.md).
  ControlChannel(int domain_id, const Scenario& s, std::optional<dds::SecurityFiles> security,
                 std::optional<dds::HostNetwork> host = std::nullopt);

  void process_lost(ProcessId who, const std::string& reason);
  void stop(const std::string& reason);

 private:
  void send(msg::ControlVerb verb, ProcessId target, const std::string& reason);

  dds::DdsContext ctx_;
  dds::HeartbeatPublisher heartbeat_;
  dds::Writer<msg::RunControl> writer_;
};

}  // namespace nmg::launcher
