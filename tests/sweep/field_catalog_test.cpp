// Which fields a sweep may vary and with what values: from the declared
// ranges, or from the base's own value where nothing is declared.
#include <gtest/gtest.h>

#include "nmg/sweep/field_catalog.h"

namespace nmg::sweep {
namespace {

TEST(FieldRules, DeclaredRangesGiveTheKind) {
  EXPECT_EQ(rule_of_declared_range("[0, 1]").kind, ValueKind::Number);
  EXPECT_EQ(rule_of_declared_range(">= 0.001").kind, ValueKind::Number);
  EXPECT_EQ(rule_of_declared_range("`true` or `false`").kind, ValueKind::Bool);
  const FieldRule choice = rule_of_declared_range("`lockstep`, `realtime`");
  EXPECT_EQ(choice.kind, ValueKind::Choice);
  EXPECT_EQ(choice.words, (std::vector<std::string>{"lockstep", "realtime"}));
  const FieldRule id = rule_of_declared_range("[0, 232] or `auto`");
  EXPECT_EQ(id.kind, ValueKind::Number);
  EXPECT_EQ(id.words, std::vector<std::string>{"auto"});
  EXPECT_EQ(rule_of_declared_range("a file path").kind, ValueKind::Text);
}

TEST(FieldRules, BaseValuesGiveTheKindOfWhatTheyWrite) {
  EXPECT_EQ(rule_of_base_value("0.25").kind, ValueKind::Number);
  EXPECT_EQ(rule_of_base_value("1e-06").kind, ValueKind::Number);
  EXPECT_EQ(rule_of_base_value("true").kind, ValueKind::Bool);
  EXPECT_EQ(rule_of_base_value("13-18").kind, ValueKind::Text);  // a breaker name, not a number
}

FieldCatalog example() {
  const std::map<std::string, std::string> leaves{
      {"time.control_period_ms", "11.1"}, {"communication.agent_link.loss", "0.0"}, {"ibrs[0].bus", "8"},
      {"plant.emt.bridge", "switching"}, {"seed", "1"}};
  const std::vector<params::DocRow> declared{
      {"time.control_period_ms", "ms", "11.1", ">= 0.001", ""},
      {"time.mode", "", "lockstep", "`lockstep`, `realtime`", ""},
      {"agents.paper.dapi.enabled", "", "true", "`true` or `false`", ""},
      {"plant.emt.bridge", "", "switching", "`switching`, `averaged`", ""}};
  return FieldCatalog(leaves, {"time", "communication", "communication.agent_link", "ibrs", "plant", "plant.emt"},
                      declared);
}

TEST(FieldCatalog, TakesValuesOfTheFieldsKind) {
  const FieldCatalog c = example();
  EXPECT_FALSE(c.problem("time.control_period_ms", "22.2"));
  EXPECT_FALSE(c.problem("time.control_period_ms", "-5"));  // out of range: the run's validation says so
  EXPECT_FALSE(c.problem("communication.agent_link.loss", "0.3"));  // known from the base only
  EXPECT_FALSE(c.problem("time.mode", "realtime"));                // declared, absent from the base
  EXPECT_FALSE(c.problem("agents.paper.dapi.enabled", "false"));
  EXPECT_FALSE(c.problem("ibrs[0].bus", "25"));
}

TEST(FieldCatalog, RefusesAWrongTypeNamingTheValue) {
  const FieldCatalog c = example();
  const auto p = c.problem("time.control_period_ms", "fast");
  ASSERT_TRUE(p);
  EXPECT_NE(p->find("'fast' is not a number"), std::string::npos) << *p;
  EXPECT_TRUE(c.problem("communication.agent_link.loss", "none"));
  EXPECT_TRUE(c.problem("agents.paper.dapi.enabled", "0.5"));
  const auto choice = c.problem("plant.emt.bridge", "ideal");
  ASSERT_TRUE(choice);
  EXPECT_NE(choice->find("switching, averaged"), std::string::npos) << *choice;
}

TEST(FieldCatalog, RefusesUnknownPathsSectionsAndReservedFields) {
  const FieldCatalog c = example();
  EXPECT_TRUE(c.path_problem("time.control_period"));  // misspelt
  EXPECT_TRUE(c.path_problem("ibrs[7].bus"));           // no such item
  const auto section = c.path_problem("communication.agent_link");
  ASSERT_TRUE(section);
  EXPECT_NE(section->find("section"), std::string::npos) << *section;
  EXPECT_TRUE(c.path_problem("seed"));
  EXPECT_TRUE(c.path_problem("dds.domain_id"));
}

}  // namespace
}  // namespace nmg::sweep
