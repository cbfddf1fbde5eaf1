#pragma once
// The merged YAML tree of a scenario with `extends` (yaml_extends.h): private
// to the scenario library, which alone sees yaml-cpp.
#include <string>

#include <yaml-cpp/yaml.h>

namespace nmg {

struct ExtendedYaml {
  YAML::Node root;
  std::string chain;  // "variant.yaml (extends base.yaml)", for error messages
};

// Throws InputError for a missing base, a cycle, or `extends` that is not a string.
ExtendedYaml load_yaml_with_extends(const std::string& file);

}  // namespace nmg
