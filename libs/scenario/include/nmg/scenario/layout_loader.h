#pragma once
// Reads an NMG layout file (docs/feeder.md, "The NMG layout"; configs/ieee123/nmg7_layout.yaml):
// every field as YamlField reads a scenario's, so a bad one is an InputError naming the file,
// the field and its line. What needs the feeder is checked later, against it
// (nmg/feeder/layout_check.hpp); what the layout alone decides is checked here: unique names,
// breakers and edges naming its microgrids, a connected communication graph.
#include <string>

#include "nmg/feeder/nmg_layout.hpp"

namespace nmg {

feeder::NmgLayout load_nmg_layout(const std::string& file);

}  // namespace nmg
