#pragma once
// The common life of a node process (plant, agent, relay): arguments from the
// launcher, dying with the launcher, stop signals, the ready
// handshake and the process status. A node's main is wiring only.
#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nmg/dds/dds_context.h"
#include "nmg/scenario/scenario.h"
#include "nmgPubSubTypes.h"

namespace nmg::dds {

struct NodeArgs {
  std::string scenario_path;
  std::string out_dir;
  int domain_id = 0;
  std::uint16_t id = 0;
  std::int64_t run_epoch_ns = 0;  // the launcher's wall-clock start of the run
  int parent_pid = 0;             // exit when this process goes away
  bool restarted = false;         // started mid-run in place of a killed one: join at the first clock seen
  int participant_id = -1;        // -1: Wiring::participant_index of the process
  std::string run_token;          // 12 hex digits from the launcher (writer_owner.h); "" none
  std::string security_dir;       // a secure run's security folder (participant_security.h); "" plain
  std::string host_address;       // on a test host: its address (HostNetwork); "" this host's loopback
  std::vector<std::string> peers;  // on a test host: the run's discovery locators
  std::optional<std::int64_t> startup_timeout_ms;  // `nmg node --startup-timeout-ms`; none: the scenario's
};

// The participant of a node process of this run.
ParticipantSpec participant_spec(const NodeArgs& args, const Scenario& s, ProcessId self);

// Parses the arguments, sets up signals and parent-death, loads the scenario
// and runs body. InputError -> exit 2, any other error -> exit 1.
int node_main(int argc, char** argv, Role role,
              const std::function<int(const NodeArgs&, const Scenario&)>& body);

// Set by SIGINT/SIGTERM, or when the parent died.
bool stop_requested();

// Announces this process's state to the launcher and the plant.
class StatusWriter {
 public:
  explicit StatusWriter(DdsContext& ctx);
  void publish(msg::ProcessState state, const std::string& detail);
  // Publishes, then waits up to `limit_ns` for every matched reader to acknowledge it: for a
  // last word before the process goes (a lost packet would otherwise go with it).
  void publish_and_wait(msg::ProcessState state, const std::string& detail, std::int64_t limit_ns);

 private:
  Writer<msg::ProcessStatus> writer_;
  ProcessId self_;
};

// Commands from the launcher (stop, a process lost).
class RunControlReader {
 public:
  explicit RunControlReader(DdsContext& ctx);
  // Returns the new commands.
  std::vector<msg::RunControl> poll();

 private:
  Reader<msg::RunControl> reader_;
};

// Polls until done() holds; false on timeout or stop request.
bool wait_for(const std::function<bool()>& done, std::int64_t timeout_ns);

}  // namespace nmg::dds
