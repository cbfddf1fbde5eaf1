#include "nmg/scenario/parameter_table.h"

#include <algorithm>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

namespace nmg::params {

std::string number_text(double v) {
  std::ostringstream out;
  out << std::setprecision(12) << v;
  return out.str();
}

std::vector<std::pair<std::string, std::string>> key_steps(const std::string& key) {
  std::vector<std::pair<std::string, std::string>> steps;
  std::string parent;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string name = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    steps.emplace_back(parent, name);
    if (dot == std::string::npos) return steps;
    parent = parent.empty() ? name : parent + "." + name;
    start = dot + 1;
  }
}

YamlField field_at(const YamlField& section, const std::string& key) {
  YamlField f = section;
  for (const auto& [parent, name] : key_steps(key)) f = f[name];
  return f;
}

void allow_declared_keys(const YamlField& section, const std::vector<std::string>& declared,
                         const std::vector<std::string>& other_keys) {
  std::map<std::string, std::set<std::string>> children;  // parent map -> the names it may hold
  children[""];
  for (const std::vector<std::string>* keys : {&declared, &other_keys}) {
    for (const std::string& key : *keys) {
      for (const auto& [parent, name] : key_steps(key)) children[parent].insert(name);
    }
  }
  for (const auto& [parent, names] : children) {
    const YamlField map = parent.empty() ? section : field_at(section, parent);
    map.allow_keys(std::vector<std::string>(names.begin(), names.end()));
  }
}

namespace {

// A table cell: a | would end the cell.
std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|') out += "\\|";
    else out += c;
  }
  return out;
}

}  // namespace

std::string markdown_table(const std::vector<DocRow>& rows) {
  std::string out = "| field | unit | default | range | meaning |\n|---|---|---|---|---|\n";
  for (const DocRow& r : rows) {
    out += "| `" + r.field + "` | " + cell(r.unit.empty() ? "-" : r.unit) + " | " + cell(r.default_value) + " | " +
           cell(r.range) + " | " + cell(r.meaning) + " |\n";
  }
  return out;
}

}  // namespace nmg::params
