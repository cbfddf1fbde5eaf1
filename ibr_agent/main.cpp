// ibr_agent: one IBR's controller as its own process. Wiring only.
#include "agent_node.h"

int main(int argc, char** argv) {
  return nmg::dds::node_main(argc, argv, nmg::Role::Agent, [](const nmg::dds::NodeArgs& args, const nmg::Scenario& s) {
    nmg::AgentNode node(args, s);
    return node.run();
  });
}
