#pragma once
// A run's own scenario: the resolved base (its `extends` merged in) with the
// run's values and seed written over it, as self-contained YAML text that can
// live in any folder (a relative feeder path made absolute, the DDS domain left
// to the launcher). And the base's fields as the sweep's catalog sees them.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "nmg/sweep/field_catalog.h"

namespace nmg::sweep {

using FieldValues = std::vector<std::pair<std::string, std::string>>;  // dotted path, value text

// A dotted path in steps: "ibrs[2].p_star_kw" -> {"ibrs", "[2]", "p_star_kw"};
// std::invalid_argument for an empty step or a malformed index.
std::vector<std::string> path_steps(const std::string& path);

// The catalog of `base_file` (InputError if it cannot be read) and every declared parameter.
FieldCatalog catalog_of_base(const std::string& base_file);

// `header` becomes the file's first comment lines. InputError naming `base_file` if a value
// cannot be placed (a list index beyond the base's list).
std::string run_scenario_yaml(const std::string& base_file, const FieldValues& values, std::int64_t seed,
                              const std::string& header);

}  // namespace nmg::sweep
