#pragma once
// Which scenario fields a sweep may vary, and what values each takes: the
// leaves of the resolved base scenario (`ibrs[2].p_star_kw` included) and every
// declared parameter (`nmg params`), whether the base writes it or not. A
// declared parameter's kind comes from its declared range; a base leaf that is
// declared nowhere takes the kind of the value the base writes. Ranges are not
// checked here: a value out of range is the run's own validation error, a row
// of sweep.csv, not a broken sweep.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "nmg/scenario/parameter_table.h"

namespace nmg::sweep {

enum class ValueKind { Number, Bool, Choice, Text };

struct FieldRule {
  ValueKind kind = ValueKind::Text;
  std::vector<std::string> words;  // Choice: the allowed names; Number: words also accepted (`auto`)
  std::string source;              // "declared" or "base", for messages
};

// The rule a declared range text implies: "[0, 1]" and ">= 0.001" a number,
// "`true` or `false`" a flag, "`a`, `b`" a choice, anything else free text.
FieldRule rule_of_declared_range(const std::string& range);
// The rule of a value as a base scenario writes it.
FieldRule rule_of_base_value(const std::string& text);

// The value as a number, if it is one (the scenario loader's reading: the whole text, finite).
std::optional<double> number_of(const std::string& text);

class FieldCatalog {
 public:
  // `base_leaves`: dotted path -> the base's scalar text; `base_sections`: paths of the base's
  // maps and lists (not values); `declared`: the docs rows of every declared parameter.
  FieldCatalog(const std::map<std::string, std::string>& base_leaves, std::vector<std::string> base_sections,
               const std::vector<params::DocRow>& declared);

  // Empty if `value` may be written at `path`, else the problem in words.
  std::optional<std::string> problem(const std::string& path, const std::string& value) const;
  // Empty if `path` names a field that takes a value.
  std::optional<std::string> path_problem(const std::string& path) const;

 private:
  std::map<std::string, FieldRule> rules_;
  std::vector<std::string> sections_;
};

}  // namespace nmg::sweep
