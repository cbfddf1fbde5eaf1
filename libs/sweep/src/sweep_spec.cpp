#include "nmg/sweep/sweep_spec.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "nmg/core/input_error.h"
#include "nmg/core/input_file.h"
#include "nmg/models/model_checks.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/yaml_field.h"
#include "nmg/sweep/run_scenario.h"
#include "nmg/sweep/sweep_values.h"

namespace nmg::sweep {

namespace fs = std::filesystem;

std::string to_string(RunMode m) { return m == RunMode::InProcess ? "in-process" : "dds"; }

namespace {

// A limit on the sample count and on the seeds, like kMaxRuns: catches a typo early.
constexpr std::int64_t kMaxSeeds = 10000;

// YamlField reads and names; the node says what shape the user wrote.
std::vector<std::string> values_of(const YAML::Node& node, const YamlField& f) {
  if (node.IsSequence()) {
    std::vector<std::string> out;
    f.for_each([&](const YamlField& v) {
      if (!v.present()) v.fail("is empty: a value is needed");
      out.push_back(v.as_string());
    });
    if (out.empty()) f.fail("must list at least one value");
    return out;
  }
  if (!node.IsMap()) f.fail("must be a list of values, {from, to, step} or {samples, min, max, seed}");
  try {
    if (f["samples"].present()) {
      f.allow_keys({"samples", "min", "max", "seed"});
      const std::int64_t count = f.required("samples").as_int_in(1, kMaxSeeds);
      const auto seed = static_cast<std::uint64_t>(f.required("seed").as_int_in(0, INT64_MAX));
      return sample_values(static_cast<std::size_t>(count), f.required("min").as_double(),
                           f.required("max").as_double(), seed);
    }
    f.allow_keys({"from", "to", "step"});
    return range_values(f.required("from").as_double(), f.required("to").as_double(), f.required("step").as_double(),
                        kMaxRuns);
  } catch (const std::invalid_argument& e) {
    f.fail(e.what());
  }
}

std::vector<std::int64_t> seeds_of(const YAML::Node& node, const YamlField& f) {
  if (!f.present()) return {1};
  std::vector<std::int64_t> seeds;
  if (!node.IsSequence()) {
    // `seeds: N`: seeds 1..N.
    const std::int64_t n = f.as_int_in(1, kMaxSeeds);
    for (std::int64_t s = 1; s <= n; ++s) seeds.push_back(s);
    return seeds;
  }
  f.for_each([&](const YamlField& s) {
    const std::int64_t seed = s.as_int_in(0, INT64_MAX);
    // Two runs of one seed would share an id and a folder.
    if (std::find(seeds.begin(), seeds.end(), seed) != seeds.end())
      s.fail("seed " + std::to_string(seed) + " is listed twice");
    seeds.push_back(seed);
  });
  if (seeds.empty()) f.fail("must list at least one seed");
  return seeds;
}

YAML::Node load_document(const std::string& file) {
  const std::string text = read_input_file(file);
  try {
    YAML::Node doc = YAML::Load(text);
    if (!doc.IsMap()) throw InputError(file, "(top level)", "must be a mapping of fields");
    return doc;
  } catch (const YAML::Exception& e) {
    throw InputError(file, "line " + std::to_string(e.mark.line + 1), "YAML syntax: " + e.msg);
  }
}

}  // namespace

SweepSpec load_sweep(const std::string& file) {
  const YAML::Node doc = load_document(file);
  const YamlField root(file, "", doc);
  root.allow_keys({"name", "base", "mode", "seeds", "timeout_s", "vary"});
  SweepSpec spec;
  spec.file = file;
  spec.name = root["name"].as_string_or(fs::path(file).stem().string());
  const YamlField base = root.required("base");
  spec.base = fs::absolute(fs::path(file).parent_path() / base.as_string()).lexically_normal().string();
  if (!fs::is_regular_file(spec.base)) base.fail("base scenario '" + spec.base + "' does not exist");
  const std::string mode = root["mode"].as_string_or("in-process");
  if (mode == "in-process") spec.mode = RunMode::InProcess;
  else if (mode == "dds") spec.mode = RunMode::Dds;
  else root["mode"].fail("must be in-process or dds, not '" + mode + "'");
  spec.seeds = seeds_of(doc["seeds"], root["seeds"]);
  spec.timeout_s = root["timeout_s"].present() ? root["timeout_s"].as_double_in(1, 1e7) : spec.timeout_s;

  // A base that is itself wrong would fail every run alike: say so once, naming the base.
  models::check_models(load_scenario(spec.base));
  const FieldCatalog catalog = catalog_of_base(spec.base);
  const YamlField vary = root["vary"];
  std::size_t runs = spec.seeds.size();
  for (const std::string& path : vary.keys()) {
    // Keys hold dots: YamlField's own [] would read them as one name, which is what we want here.
    const YAML::Node node = doc["vary"][path];
    const YamlField f(file, "vary." + path, node);
    try {
      path_steps(path);
    } catch (const std::invalid_argument& e) {
      f.fail(e.what());
    }
    if (auto problem = catalog.path_problem(path)) f.fail(*problem);
    VariedField field{path, values_of(node, f)};
    for (const std::string& v : field.values)
      if (auto problem = catalog.problem(path, v)) f.fail(*problem);
    runs *= field.values.size();
    if (runs > kMaxRuns) f.fail("the sweep would have more than " + std::to_string(kMaxRuns) + " runs");
    spec.fields.push_back(std::move(field));
  }
  return spec;
}

}  // namespace nmg::sweep
