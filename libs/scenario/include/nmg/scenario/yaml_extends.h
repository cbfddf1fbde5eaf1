#pragma once
// `extends: BASE.yaml` at the top of a scenario: the file is BASE (a path
// relative to the file) with this file's fields laid over it. Maps merge key
// by key, recursively; any other value (a sequence, a scalar) replaces the
// base's whole. So a variant states only what it changes.
// The merge itself is private to the library (src/yaml_extends_node.hpp).
#include <string>

namespace nmg {

// The file with its bases merged in, as YAML text that needs no base: what a
// run's folder keeps as scenario.yaml.
std::string resolved_yaml_text(const std::string& file);

}  // namespace nmg
