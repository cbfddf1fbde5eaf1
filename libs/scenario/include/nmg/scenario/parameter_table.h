#pragma once
// Every scenario parameter is declared once, in a table beside the section it
// belongs to: its key, unit, range and one-line meaning, and where it lands in
// the section's typed struct. The reader, the allowed keys, the range checks
// and the tables of docs/scenario.md (`nmg params`) all follow from it. A
// parameter's default is the struct member's initial value, read back, so it
// too is written in one place (paper_parameters.h and the models' structs).
#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "nmg/scenario/yaml_field.h"

namespace nmg::params {

// Converts a value as the scenario writes it (kHz, %, degrees) to the unit the
// struct keeps, and back for the docs.
struct Conversion {
  double (*to_stored)(double);
  double (*to_written)(double);
};
inline constexpr Conversion kAsWritten{[](double v) { return v; }, [](double v) { return v; }};
inline constexpr Conversion kPercentToFraction{[](double pct) { return 0.01 * pct; },
                                               [](double fraction) { return 100.0 * fraction; }};

template <class Section>
struct Parameter {
  std::string key;      // relative to the section: "droop.m_rad_s_per_w"
  std::string unit;     // as the docs show it; empty for none
  std::string range;    // "[0, 1000]", "`a` or `b`"
  std::string meaning;  // one line, with its source
  std::function<void(const YamlField&, Section&)> read;  // the field is present
  std::function<std::string(const Section&)> written_default;
};

template <class Section>
using Table = std::vector<Parameter<Section>>;

// A value as a person writes it: 11.1, 1e-06, 0.5.
std::string number_text(double v);

// Accessors name a member, also nested ones: [](auto& s) -> auto& { return s.droop.m; }.
template <class Section, class Access>
Parameter<Section> real(std::string key, Access member, double lo, double hi, std::string unit, std::string meaning,
                        Conversion conversion = kAsWritten) {
  return {std::move(key), std::move(unit), "[" + number_text(lo) + ", " + number_text(hi) + "]", std::move(meaning),
          [member, lo, hi, conversion](const YamlField& f, Section& s) {
            member(s) = conversion.to_stored(f.as_double_in(lo, hi));
          },
          [member, conversion](const Section& s) {
            return number_text(conversion.to_written(member(const_cast<Section&>(s))));
          }};
}

template <class Section, class Access>
Parameter<Section> integer(std::string key, Access member, std::int64_t lo, std::int64_t hi, std::string meaning) {
  return {std::move(key), "", "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]", std::move(meaning),
          [member, lo, hi](const YamlField& f, Section& s) {
            member(s) = static_cast<std::remove_reference_t<decltype(member(s))>>(f.as_int_in(lo, hi));
          },
          [member](const Section& s) { return std::to_string(member(const_cast<Section&>(s))); }};
}

// A duration written in the unit its key ends in (`_ms`, `_s`), kept as integer ns.
template <class Section, class Access>
Parameter<Section> duration(std::string key, Access member, double unit_ns, double min_value, std::string unit,
                            std::string meaning) {
  return {std::move(key), std::move(unit), ">= " + number_text(min_value), std::move(meaning),
          [member, unit_ns, min_value](const YamlField& f, Section& s) {
            member(s) = f.as_duration_ns(unit_ns, min_value);
          },
          [member, unit_ns](const Section& s) {
            return number_text(static_cast<double>(member(const_cast<Section&>(s))) / unit_ns);
          }};
}

template <class Section, class Access>
Parameter<Section> flag(std::string key, Access member, std::string meaning) {
  return {std::move(key), "", "`true` or `false`", std::move(meaning),
          [member](const YamlField& f, Section& s) { member(s) = f.as_bool(); },
          [member](const Section& s) -> std::string { return member(const_cast<Section&>(s)) ? "true" : "false"; }};
}

// One of named values; the error lists them.
template <class Section, class Access, class Value>
Parameter<Section> choice(std::string key, Access member, std::vector<std::pair<std::string, Value>> names,
                          std::string meaning) {
  std::string range;
  for (const auto& n : names) range += (range.empty() ? "`" : ", `") + n.first + "`";
  return {std::move(key), "", range, std::move(meaning),
          [member, names](const YamlField& f, Section& s) {
            const std::string given = f.as_string();
            std::string list;
            for (const auto& [name, value] : names) {
              if (name == given) {
                member(s) = value;
                return;
              }
              list += (list.empty() ? "" : " or ") + name;
            }
            f.fail("must be " + list + ", not '" + given + "'");
          },
          [member, names](const Section& s) -> std::string {
            for (const auto& [name, value] : names)
              if (member(const_cast<Section&>(s)) == value) return name;
            return "?";
          }};
}

template <class Section, class Access>
Parameter<Section> text(std::string key, Access member, std::string range, std::string meaning) {
  return {std::move(key), "", std::move(range), std::move(meaning),
          [member](const YamlField& f, Section& s) { member(s) = f.as_string(); },
          [member](const Section& s) -> std::string {
            const std::string& v = member(const_cast<Section&>(s));
            return v.empty() ? "none" : v;
          }};
}

// A parameter whose default the docs state in words (it depends on other
// fields, or it is required): the given parameter with that text as default.
template <class Section>
Parameter<Section> with_default_text(Parameter<Section> p, std::string default_text) {
  p.written_default = [default_text](const Section&) { return default_text; };
  return p;
}

// A key's parent maps: "a.b.c" -> {"", "a", "a.b"} with their child names.
std::vector<std::pair<std::string, std::string>> key_steps(const std::string& key);

// The field at a dotted key below the section.
YamlField field_at(const YamlField& section, const std::string& key);

// Refuses any key of the section (or of its nested maps) that no parameter
// declares and `other_keys` (read by hand: lists, structure) does not name.
void allow_declared_keys(const YamlField& section, const std::vector<std::string>& declared,
                         const std::vector<std::string>& other_keys);

template <class Section>
std::vector<std::string> keys_of(const Table<Section>& table) {
  std::vector<std::string> keys;
  for (const auto& p : table) keys.push_back(p.key);
  return keys;
}

// Reads every declared parameter present in the section into `s`; the others
// keep their defaults.
template <class Section>
void read_section(const YamlField& section, const Table<Section>& table, Section& s,
                  const std::vector<std::string>& other_keys = {}) {
  allow_declared_keys(section, keys_of(table), other_keys);
  for (const auto& p : table) {
    const YamlField f = field_at(section, p.key);
    if (f.present()) p.read(f, s);
  }
}

// One row of the docs' tables.
struct DocRow {
  std::string field, unit, default_value, range, meaning;
};

template <class Section>
std::vector<DocRow> doc_rows(const std::string& prefix, const Table<Section>& table, const Section& defaults = {}) {
  std::vector<DocRow> rows;
  for (const auto& p : table) {
    rows.push_back({prefix.empty() ? p.key : prefix + "." + p.key, p.unit, p.written_default(defaults), p.range,
                    p.meaning});
  }
  return rows;
}

// The rows as the Markdown table docs/scenario.md holds.
std::string markdown_table(const std::vector<DocRow>& rows);

}  // namespace nmg::params
