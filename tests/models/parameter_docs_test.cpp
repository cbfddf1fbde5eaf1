// The parameter tables of docs/scenario.md are the declarations' tables: a
// parameter added, renamed, or given another default, unit or range without
// the docs following fails here. And the declarations read what they say.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "nmg/models/model_parameters.h"
#include "nmg/models/parameter_docs.h"
#include "nmg/scenario/scenario_loader.h"
#include "nmg/scenario/scenario_parameters.h"

namespace nmg::models {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ParameterDocs, ScenarioMdHoldsTheDeclaredTables) {
  const std::string path = NMG_SOURCE_DIR "/docs/scenario.md";
  const std::string docs = read_text(path);
  for (const std::string& section : parameter_sections()) {
    EXPECT_NE(docs.find("<!-- parameters: " + section + " -->"), std::string::npos)
        << path << " has no table for " << section;
  }
  EXPECT_EQ(with_parameter_tables(docs), docs)
      << path << " disagrees with the declarations: run `nmg params --update-docs docs/scenario.md`";
}

TEST(ParameterDocs, EveryKeyIsUniqueAndHasAMeaning) {
  for (const std::string& section : parameter_sections()) {
    const std::vector<params::DocRow> rows = section_doc_rows(section);
    ASSERT_FALSE(rows.empty()) << section;
    std::set<std::string> seen;
    for (const params::DocRow& r : rows) {
      EXPECT_TRUE(seen.insert(r.field).second) << r.field << " declared twice";
      EXPECT_FALSE(r.meaning.empty()) << r.field;
      EXPECT_FALSE(r.default_value.empty()) << r.field;
    }
  }
}

TEST(ParameterDocs, AnUnknownMarkerIsAnError) {
  EXPECT_THROW(with_parameter_tables("<!-- parameters: nowhere -->\n<!-- /parameters -->"), std::invalid_argument);
  EXPECT_THROW(with_parameter_tables("<!-- parameters: time -->\n"), std::invalid_argument);
}

// The defaults the docs print are the values a scenario without the section
// runs with, written back in the field's unit: Table I's 2.5 degrees, Table II's
// 60 Hz, the paper's 11.1 ms (checked against the paper's numbers, not the code).
TEST(ParameterDocs, DefaultsAreShownInTheFieldsUnit) {
  auto default_of = [](const std::vector<params::DocRow>& rows, const std::string& field) {
    for (const auto& r : rows)
      if (r.field == field) return r.default_value;
    return std::string("(missing)");
  };
  EXPECT_EQ(default_of(scenario_doc_rows("time"), "time.control_period_ms"), "11.1");
  EXPECT_EQ(default_of(model_doc_rows("agents.paper"), "agents.paper.sync_check.max_phase_sum_deg"), "2.5");
  EXPECT_EQ(default_of(model_doc_rows("agents.paper"), "agents.paper.sync_check.max_frequency_error_hz"), "0.01");
  EXPECT_EQ(default_of(model_doc_rows("agents.paper"), "agents.paper.sync_check.max_voltage_error_percent"), "1");
  EXPECT_EQ(default_of(model_doc_rows("agents.paper"), "agents.paper.droop.f_star_hz"), "60");
  EXPECT_EQ(default_of(model_doc_rows("agents.paper"), "agents.paper.droop.m_rad_s_per_w"), "1e-06");
  EXPECT_EQ(default_of(model_doc_rows("agents.paper"), "agents.paper.dapi.xi"), "0.05");
}

// A value written in the field's unit lands in the struct's unit.
TEST(ParameterDocs, AReadValueIsConvertedToTheStructsUnit) {
  const std::string dir = ::testing::TempDir();
  const std::string path = dir + "/param_units.yaml";
  std::ofstream(path) << "extends: " NMG_SOURCE_DIR "/configs/ieee123_nmg7.yaml\n"
                      << "agents:\n  paper:\n    sync_check: {max_phase_sum_deg: 180, max_voltage_error_percent: 3, "
                         "dwell_s: 0.25}\n    droop: {f_star_hz: 50}\n";
  const PaperAgentSection a = paper_agent_section(load_scenario(path));
  EXPECT_DOUBLE_EQ(a.controller.sync_local.max_phase_sum_rad, 3.141592653589793);
  EXPECT_DOUBLE_EQ(a.controller.sync_local.max_voltage_error_fraction, 0.03);
  EXPECT_EQ(a.controller.sync_local.dwell_ns, 250'000'000);
  EXPECT_DOUBLE_EQ(a.controller.droop.omega_star_rad_s, 2.0 * 3.141592653589793 * 50.0);
  std::remove(path.c_str());
}

// Keys no declaration names are refused, at every level of a section.
TEST(ParameterDocs, AnUndeclaredKeyIsRefusedWithTheAllowedOnes) {
  const std::string path = ::testing::TempDir() + "/param_unknown.yaml";
  std::ofstream(path) << "extends: " NMG_SOURCE_DIR "/configs/ieee123_nmg7.yaml\n"
                      << "agents:\n  paper:\n    dapi: {k_s: 1.7, kapa_s: 0.1}\n";
  try {
    (void)paper_agent_section(load_scenario(path));
    ADD_FAILURE() << "kapa_s was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.field()).find("agents.paper.dapi.kapa_s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.problem()).find("kappa_s"), std::string::npos) << e.what();
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace nmg::models
