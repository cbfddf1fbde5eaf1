#pragma once
// The `faults` and `policies` sections of a scenario (docs/faults.md). Read
// after the topology and the communication graph, which they refer to.
#include "nmg/scenario/scenario.h"
#include "nmg/scenario/yaml_field.h"

namespace nmg {

// InputError naming the fault's index and field for an unknown process, a
// link that does not exist, a time outside the run, or an impossible order
// (a restart without a kill, overlapping faults of one process).
void read_faults(const YamlField& faults, Scenario& s);
// `fault_points`: buses declared for on-demand shorts (checked against the feeder with the plant).
void read_fault_points(const YamlField& points, Scenario& s);
void read_policies(const YamlField& policies, Scenario& s);

}  // namespace nmg
