// plant: the network physics and time master of a run, as its own process. Wiring only.
#include "plant_node.h"

int main(int argc, char** argv) {
  return nmg::dds::node_main(argc, argv, nmg::Role::Plant, [](const nmg::dds::NodeArgs& args, const nmg::Scenario& s) {
    nmg::PlantNode node(args, s);
    return node.run();
  });
}
