// breaker_relay: one inter-MG breaker's relay as its own process. Wiring only.
#include "relay_node.h"

int main(int argc, char** argv) {
  return nmg::dds::node_main(argc, argv, nmg::Role::Relay, [](const nmg::dds::NodeArgs& args, const nmg::Scenario& s) {
    nmg::RelayNode node(args, s);
    return node.run();
  });
}
