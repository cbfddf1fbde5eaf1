#pragma once
// A YAML node that knows where it is (file, dotted path, line), so every
// error names the file, the field and the problem. Unknown keys are errors:
// a misspelt field must never be silently ignored. yaml-cpp stays private to
// the scenario library: the node is held behind a pointer.
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nmg/core/input_error.h"

namespace YAML {
class Node;
}

namespace nmg {

class YamlField {
 public:
  YamlField(std::string file, std::string path, const YAML::Node& node);

  // Loads a file; a missing or unparsable file is an InputError.
  static YamlField load_file(const std::string& file);
  // A field that is not there: every read gives its fallback.
  static YamlField absent(std::string file, std::string path);

  bool present() const;
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  // Child of a map; absent children are returned not present.
  YamlField operator[](const std::string& key) const;
  YamlField required(const std::string& key) const;

  // Sequence access.
  std::size_t size() const;
  YamlField at(std::size_t i) const;
  void for_each(const std::function<void(const YamlField&)>& f) const;

  // A map's keys in file order; none when absent.
  std::vector<std::string> keys() const;

  // The map must hold only these keys.
  void allow_keys(std::initializer_list<const char*> keys) const;
  void allow_keys(const std::vector<std::string>& keys) const;

  std::string as_string() const;
  bool as_bool() const;
  double as_double() const;
  std::int64_t as_int() const;
  double as_double_in(double lo, double hi) const;
  std::int64_t as_int_in(std::int64_t lo, std::int64_t hi) const;
  // A duration given in the unit the field name says, as integer ns.
  std::int64_t as_duration_ns(double unit_ns, double min_value = 0.0) const;

  std::string as_string_or(const std::string& fallback) const { return present() ? as_string() : fallback; }
  bool as_bool_or(bool fallback) const { return present() ? as_bool() : fallback; }
  double as_double_or(double fallback) const { return present() ? as_double() : fallback; }

  [[noreturn]] void fail(const std::string& problem) const;
  std::string where() const;  // "path (line N)"

 private:
  void expect_map() const;
  void expect_sequence() const;

  std::string file_;
  std::string path_;
  std::shared_ptr<const YAML::Node> node_;
};

}  // namespace nmg
