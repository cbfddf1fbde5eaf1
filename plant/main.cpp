// plant: the network physics and time master of a run, as its own process.
// Wiring only: the scenario's plant model into the leader node.
#include "nmg/dds/leader_node.h"
#include "nmg/models/model_factory.h"
#include "nmg/models/paper_params.h"

int main(int argc, char** argv) {
  return nmg::dds::node_main(argc, argv, nmg::Role::Plant, [](const nmg::dds::NodeArgs& args, const nmg::Scenario& s) {
    nmg::dds::LeaderNode node(args, s, nmg::models::make_plant_model(s), nmg::models::table1_closing_limits(s));
    return node.run();
  });
}
