#include "nmg/sweep/run_scenario.h"

#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <yaml-cpp/yaml.h>

#include "nmg/core/input_error.h"
#include "nmg/models/parameter_docs.h"
#include "nmg/scenario/yaml_extends.h"

namespace nmg::sweep {

namespace fs = std::filesystem;

std::vector<std::string> path_steps(const std::string& path) {
  std::vector<std::string> steps;
  std::string word;
  auto end_word = [&](bool required) {
    if (word.empty() && required) throw std::invalid_argument("'" + path + "' has an empty step");
    if (!word.empty()) steps.push_back(word);
    word.clear();
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const char c = path[i];
    if (c == '.') {
      end_word(steps.empty() || steps.back().front() != '[');
    } else if (c == '[') {
      end_word(true);
      const std::size_t close = path.find(']', i);
      const std::string index = close == std::string::npos ? "" : path.substr(i + 1, close - i - 1);
      if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos)
        throw std::invalid_argument("'" + path + "' has a list index that is not a number in [ ]");
      steps.push_back("[" + index + "]");
      i = close;
    } else {
      word += c;
    }
  }
  end_word(true);
  return steps;
}

namespace {

YAML::Node resolved_tree(const std::string& base_file) {
  try {
    return YAML::Load(resolved_yaml_text(base_file));
  } catch (const YAML::Exception& e) {
    throw InputError(base_file, "(file)", std::string("resolved YAML does not parse: ") + e.what());
  }
}

void collect(const YAML::Node& node, const std::string& path, std::map<std::string, std::string>& leaves,
             std::vector<std::string>& sections) {
  if (node.IsScalar()) {
    leaves[path] = node.Scalar();
    return;
  }
  if (!path.empty()) sections.push_back(path);
  if (node.IsMap()) {
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      collect(kv.second, path.empty() ? key : path + "." + key, leaves, sections);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) collect(node[i], path + "[" + std::to_string(i) + "]", leaves, sections);
  }
}

std::vector<params::DocRow> every_declared_row() {
  std::vector<params::DocRow> rows;
  for (const std::string& section : models::parameter_sections()) {
    const auto more = models::section_doc_rows(section);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  return rows;
}

std::size_t index_of(const std::string& step) { return std::stoul(step.substr(1, step.size() - 2)); }

// Recursion, not a moving YAML::Node: assigning one Node to another overwrites the first's content.
void place(YAML::Node node, const std::vector<std::string>& steps, std::size_t at, const std::string& value,
           const std::string& base_file, const std::string& path) {
  const std::string& step = steps[at];
  const bool last = at + 1 == steps.size();
  if (step.front() == '[') {
    const std::size_t i = index_of(step);
    if (!node.IsSequence() || i >= node.size())
      throw InputError(base_file, path, "the base scenario has no list item " + step + " there");
    if (last) node[i] = value;
    else place(node[i], steps, at + 1, value, base_file, path);
    return;
  }
  if (!node.IsMap()) throw InputError(base_file, path, "the base scenario has a value, not a section, before " + step);
  if (last) {
    node[step] = value;
    return;
  }
  if (!std::as_const(node)[step]) node[step] = YAML::Node(YAML::NodeType::Map);
  place(node[step], steps, at + 1, value, base_file, path);
}

// The EMT plant takes a relative feeder path from the scenario file's folder
// (libs/models emt_plant_params.cpp): the run's file lives elsewhere.
void make_feeder_absolute(YAML::Node root, const std::string& base_file) {
  const YAML::Node plant = std::as_const(root)["plant"];
  if (!plant || !plant.IsMap()) return;
  const YAML::Node emt = plant["emt"];
  if (!emt || !emt.IsMap() || !emt["feeder"] || !emt["feeder"].IsScalar()) return;
  const fs::path given = emt["feeder"].Scalar();
  if (given.is_absolute()) return;
  root["plant"]["emt"]["feeder"] = fs::absolute(fs::path(base_file).parent_path() / given).lexically_normal().string();
}

}  // namespace

FieldCatalog catalog_of_base(const std::string& base_file) {
  std::map<std::string, std::string> leaves;
  std::vector<std::string> sections;
  collect(resolved_tree(base_file), "", leaves, sections);
  return FieldCatalog(leaves, sections, every_declared_row());
}

std::string run_scenario_yaml(const std::string& base_file, const FieldValues& values, std::int64_t seed,
                              const std::string& header) {
  YAML::Node root = resolved_tree(base_file);
  for (const auto& [path, value] : values) place(root, path_steps(path), 0, value, base_file, path);
  root["seed"] = seed;
  if (const YAML::Node dds = std::as_const(root)["dds"]; dds && dds.IsMap() && dds["domain_id"]) root["dds"].remove("domain_id");
  make_feeder_absolute(root, base_file);
  YAML::Emitter out;
  out << root;
  std::ostringstream text;
  std::istringstream lines(header);
  for (std::string line; std::getline(lines, line);) text << "# " << line << "\n";
  text << out.c_str() << "\n";
  return text.str();
}

}  // namespace nmg::sweep
