#include "nmg/scenario/yaml_field.h"

#include <yaml-cpp/yaml.h>

#include "nmg/scenario/parameter_table.h"
#include "yaml_extends_node.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace nmg {

YamlField::YamlField(std::string file, std::string path, const YAML::Node& node)
    : file_(std::move(file)), path_(std::move(path)), node_(std::make_shared<const YAML::Node>(node)) {}

YamlField YamlField::load_file(const std::string& file) {
  ExtendedYaml loaded = load_yaml_with_extends(file);
  return YamlField(loaded.chain, "", loaded.root);
}

YamlField YamlField::absent(std::string file, std::string path) {
  return YamlField(std::move(file), std::move(path), YAML::Node());
}

bool YamlField::present() const { return node_->IsDefined() && !node_->IsNull(); }

std::string YamlField::where() const {
  std::string w = path_.empty() ? "(top level)" : path_;
  if (node_->IsDefined() && node_->Mark().line >= 0) w += " (line " + std::to_string(node_->Mark().line + 1) + ")";
  return w;
}

void YamlField::fail(const std::string& problem) const { throw InputError(file_, where(), problem); }

void YamlField::expect_map() const {
  if (!node_->IsMap()) fail("must be a mapping of fields");
}

void YamlField::expect_sequence() const {
  if (!node_->IsSequence()) fail("must be a list");
}

YamlField YamlField::operator[](const std::string& key) const {
  const std::string child_path = path_.empty() ? key : path_ + "." + key;
  if (!present()) return YamlField(file_, child_path, YAML::Node());
  expect_map();
  return YamlField(file_, child_path, (*node_)[key]);
}

YamlField YamlField::required(const std::string& key) const {
  YamlField f = (*this)[key];
  if (!f.present()) {
    if (!present()) fail("is required (it must contain '" + key + "')");
    throw InputError(file_, f.path_, "is required but missing (in " + where() + ")");
  }
  return f;
}

std::size_t YamlField::size() const {
  if (!present()) return 0;
  expect_sequence();
  return node_->size();
}

YamlField YamlField::at(std::size_t i) const {
  expect_sequence();
  return YamlField(file_, path_ + "[" + std::to_string(i) + "]", (*node_)[i]);
}

void YamlField::for_each(const std::function<void(const YamlField&)>& f) const {
  for (std::size_t i = 0; i < size(); ++i) f(at(i));
}

std::vector<std::string> YamlField::keys() const {
  std::vector<std::string> out;
  if (!present()) return out;
  expect_map();
  for (const auto& kv : *node_) {
    if (!kv.first.IsScalar()) YamlField(file_, path_, kv.first).fail("a field name must be a plain word");
    out.push_back(kv.first.as<std::string>());
  }
  return out;
}

void YamlField::allow_keys(std::initializer_list<const char*> keys) const {
  allow_keys(std::vector<std::string>(keys.begin(), keys.end()));
}

void YamlField::allow_keys(const std::vector<std::string>& keys) const {
  if (!present()) return;
  expect_map();
  std::set<std::string> allowed(keys.begin(), keys.end());
  for (const auto& kv : *node_) {
    if (!kv.first.IsScalar()) YamlField(file_, path_, kv.first).fail("a field name must be a plain word");
    const std::string k = kv.first.as<std::string>();
    if (!allowed.count(k)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      YamlField(file_, path_.empty() ? k : path_ + "." + k, kv.first)
          .fail("unknown field (allowed here: " + list + ")");
    }
  }
}

std::string YamlField::as_string() const {
  if (!present()) fail("is required but missing");
  if (!node_->IsScalar()) fail("must be a single value, not a list or mapping");
  return node_->as<std::string>();
}

bool YamlField::as_bool() const {
  const std::string s = as_string();
  if (s == "true" || s == "yes" || s == "on") return true;
  if (s == "false" || s == "no" || s == "off") return false;
  fail("must be true or false, not '" + s + "'");
}

double YamlField::as_double() const {
  const std::string s = as_string();
  try {
    std::size_t used = 0;
    const double v = std::stod(s, &used);
    if (used != s.size() || !std::isfinite(v)) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    fail("must be a number, not '" + s + "'");
  }
}

std::int64_t YamlField::as_int() const {
  const std::string s = as_string();
  try {
    std::size_t used = 0;
    const long long v = std::stoll(s, &used);
    if (used != s.size()) throw std::invalid_argument(s);
    return v;
  } catch (const std::exception&) {
    fail("must be a whole number, not '" + s + "'");
  }
}

double YamlField::as_double_in(double lo, double hi) const {
  const double v = as_double();
  if (v < lo || v > hi) fail("must be between " + params::number_text(lo) + " and " + params::number_text(hi));
  return v;
}

std::int64_t YamlField::as_int_in(std::int64_t lo, std::int64_t hi) const {
  const std::int64_t v = as_int();
  if (v < lo || v > hi) fail("must be between " + std::to_string(lo) + " and " + std::to_string(hi));
  return v;
}

std::int64_t YamlField::as_duration_ns(double unit_ns, double min_value) const {
  const double v = as_double();
  if (v < min_value) fail("must be at least " + params::number_text(min_value));
  const double ns = v * unit_ns;
  if (ns > 9.0e18) fail("is too large");
  return std::llround(ns);
}

}  // namespace nmg
