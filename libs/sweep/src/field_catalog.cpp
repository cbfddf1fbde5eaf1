#include "nmg/sweep/field_catalog.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace nmg::sweep {

namespace {

// The `names` between backticks of a range text.
std::vector<std::string> backticked(const std::string& text) {
  std::vector<std::string> out;
  std::size_t at = 0;
  while (true) {
    const std::size_t open = text.find('`', at);
    if (open == std::string::npos) return out;
    const std::size_t close = text.find('`', open + 1);
    if (close == std::string::npos) return out;
    out.push_back(text.substr(open + 1, close - open - 1));
    at = close + 1;
  }
}

bool is_flag_word(const std::string& s) {
  // What the scenario loader's YamlField::as_bool takes.
  for (const char* w : {"true", "false", "yes", "no", "on", "off"})
    if (s == w) return true;
  return false;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// Written by the launcher for each run, never by a sweep (docs/sweeps.md).
const std::map<std::string, std::string>& reserved_fields() {
  static const std::map<std::string, std::string> reserved{
      {"seed", "the seeds are the sweep's `seeds:`, not a varied field"},
      {"dds.domain_id", "each run takes a free DDS domain of its own; a sweep cannot fix it"},
      {"extends", "the base is the sweep's `base:`"}};
  return reserved;
}

}  // namespace

std::optional<double> number_of(const std::string& text) {
  try {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used != text.size() || !std::isfinite(v)) return std::nullopt;
    return v;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

FieldRule rule_of_declared_range(const std::string& range) {
  const std::vector<std::string> words = backticked(range);
  if (range.rfind("[", 0) == 0 || range.rfind(">=", 0) == 0) return {ValueKind::Number, words, "declared"};
  if (words.size() == 2 && words[0] == "true" && words[1] == "false") return {ValueKind::Bool, {}, "declared"};
  if (!words.empty() && range.front() == '`') return {ValueKind::Choice, words, "declared"};
  return {ValueKind::Text, {}, "declared"};
}

FieldRule rule_of_base_value(const std::string& text) {
  if (number_of(text)) return {ValueKind::Number, {}, "base"};
  if (is_flag_word(text)) return {ValueKind::Bool, {}, "base"};
  return {ValueKind::Text, {}, "base"};
}

FieldCatalog::FieldCatalog(const std::map<std::string, std::string>& base_leaves, std::vector<std::string> base_sections,
                           const std::vector<params::DocRow>& declared)
    : sections_(std::move(base_sections)) {
  for (const auto& [path, text] : base_leaves) rules_[path] = rule_of_base_value(text);
  // A declaration says more than an example value: it wins.
  for (const auto& row : declared) rules_[row.field] = rule_of_declared_range(row.range);
}

std::optional<std::string> FieldCatalog::path_problem(const std::string& path) const {
  if (const auto r = reserved_fields().find(path); r != reserved_fields().end()) return r->second;
  if (rules_.count(path)) return std::nullopt;
  if (std::find(sections_.begin(), sections_.end(), path) != sections_.end())
    return "is a section or a list of the scenario, not a value: vary one of its fields";
  return "is no field of the base scenario and no declared parameter (`nmg params` lists them; list items are "
         "written like ibrs[0].p_star_kw)";
}

std::optional<std::string> FieldCatalog::problem(const std::string& path, const std::string& value) const {
  if (auto p = path_problem(path)) return p;
  const FieldRule& rule = rules_.at(path);
  const bool listed = std::find(rule.words.begin(), rule.words.end(), value) != rule.words.end();
  switch (rule.kind) {
    case ValueKind::Number:
      if (number_of(value) || listed) return std::nullopt;
      return "value '" + value + "' is not a number" + (rule.words.empty() ? "" : " nor " + joined(rule.words)) +
             " (the " + (rule.source == "base" ? "base scenario writes a number here" : "declared range is a number") +
             ")";
    case ValueKind::Bool:
      if (is_flag_word(value)) return std::nullopt;
      return "value '" + value + "' is not true or false";
    case ValueKind::Choice:
      if (listed) return std::nullopt;
      return "value '" + value + "' is not one of " + joined(rule.words);
    case ValueKind::Text: return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace nmg::sweep
