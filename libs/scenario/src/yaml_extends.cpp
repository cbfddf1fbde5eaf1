#include "nmg/scenario/yaml_extends.h"

#include "yaml_extends_node.hpp"

#include <filesystem>
#include <utility>
#include <vector>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"

namespace nmg {
namespace {

constexpr int kMaxDepth = 8;  // a longer chain is a mistake, not a design

// Fields whose value is a file path taken from the folder of the scenario file that writes
// it (docs/scenario.md). The top-level file's stay as written and are resolved where they
// are read; a base file's are made absolute here, before its tree is merged into one whose
// file may sit in another folder, and so are all in the resolved copy a run folder keeps.
const std::vector<std::vector<const char*>> kFilePathFields = {{"plant", "emt", "feeder"}, {"layout"}};

void anchor_file_paths(YAML::Node root, const std::filesystem::path& folder) {
  for (const auto& keys : kFilePathFields) {
    YAML::Node node = root;  // reset(), not =: a Node's operator= writes into the tree
    bool found = true;
    for (const char* key : keys) {
      found = node.IsMap() && std::as_const(node)[key];
      if (!found) break;
      node.reset(node[key]);
    }
    if (!found || !node.IsScalar()) continue;
    const std::filesystem::path given = node.as<std::string>();
    if (!given.empty() && given.is_relative()) node = std::filesystem::absolute(folder / given).lexically_normal().string();
  }
}

YAML::Node load_one(const std::string& file) {
  const std::string text = read_input_file(file);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsMap()) throw InputError(file, "(top level)", "must be a mapping of fields");
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(file, "line " + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
  }
}

// `over` laid on `base`, which it changes. Nodes are linked, not cloned: yaml-cpp's Clone
// drops every node's line, and the errors name it. Both trees are fresh from their files.
YAML::Node merged(YAML::Node base, const YAML::Node& over, const std::string& file) {
  if (!base.IsMap() || !over.IsMap()) return over;
  for (const auto& kv : over) {
    if (!kv.first.IsScalar()) {
      throw InputError(file, "line " + std::to_string(kv.first.Mark().line + 1), "a field name must be a plain word");
    }
    const std::string key = kv.first.as<std::string>();
    if (std::as_const(base)[key]) base[key] = merged(base[key], kv.second, file);
    else base.force_insert(kv.first, kv.second);  // the key node keeps its line too
  }
  return base;
}

ExtendedYaml load(const std::string& file, std::vector<std::string>& seen) {
  YAML::Node root = load_one(file);
  const YAML::Node extends = root["extends"];
  if (!extends) return {root, file};
  if (!extends.IsScalar()) throw InputError(file, "extends", "must be the path of a base scenario file");
  const std::filesystem::path base_path =
      std::filesystem::path(file).parent_path() / extends.as<std::string>();
  const std::string base_file = base_path.lexically_normal().string();
  const std::string canonical = std::filesystem::weakly_canonical(base_path).string();
  for (const std::string& s : seen) {
    if (s == canonical) throw InputError(file, "extends", base_file + " extends this file again (a cycle)");
  }
  if (static_cast<int>(seen.size()) >= kMaxDepth) {
    throw InputError(file, "extends", "more than " + std::to_string(kMaxDepth) + " levels of extends");
  }
  if (!std::filesystem::exists(base_path)) throw InputError(file, "extends", base_file + " does not exist");
  if (!std::filesystem::is_regular_file(base_path)) throw InputError(file, "extends", base_file + " is not a file");
  seen.push_back(canonical);
  const ExtendedYaml base = load(base_file, seen);
  anchor_file_paths(base.root, base_path.parent_path());
  root.remove("extends");
  return {merged(base.root, root, file), file + " (extends " + base.chain + ")"};
}

}  // namespace

std::string resolved_yaml_text(const std::string& file) {
  const ExtendedYaml loaded = load_yaml_with_extends(file);
  // The copy lives in another folder (a run's): its file paths must not depend on it.
  anchor_file_paths(loaded.root, std::filesystem::path(file).parent_path());
  YAML::Emitter out;
  out << loaded.root;
  return "# " + loaded.chain + ", resolved\n" + out.c_str() + "\n";
}

ExtendedYaml load_yaml_with_extends(const std::string& file) {
  std::vector<std::string> seen{std::filesystem::weakly_canonical(file).string()};
  return load(file, seen);
}

}  // namespace nmg
