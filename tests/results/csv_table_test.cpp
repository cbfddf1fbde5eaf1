#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "nmg/core/input_error.h"
#include "nmg/results/csv_table.h"

namespace nmg::results {
namespace {

TEST(CsvTable, ReadsHeaderAndRowsAsRecorded) {
  const Table t = parse_csv_table("tick,time_s,a_w,b\n0,0.000000,1.5,-2\n3,0.033300,2.5e3,0\n", "x.csv");
  ASSERT_EQ(t.columns().size(), 4u);
  EXPECT_EQ(t.column("a_w"), 2u);
  EXPECT_FALSE(t.column("c").has_value());
  ASSERT_EQ(t.row_count(), 2u);
  EXPECT_EQ(t.tick(1), 3);
  EXPECT_DOUBLE_EQ(t.time_s(1), 0.0333);
  EXPECT_DOUBLE_EQ(t.at(1, 2), 2500.0);
  EXPECT_EQ(t.row_of_tick(3), 1u);
  EXPECT_FALSE(t.row_of_tick(1).has_value());
}

TEST(CsvTable, ReadsNonFiniteValuesAsPrintedByPercentG) {
  const Table t = parse_csv_table("tick,time_s,x,y,z\n0,0,nan,-nan,-inf\n", "x.csv");
  EXPECT_TRUE(std::isnan(t.at(0, 2)));
  EXPECT_TRUE(std::isnan(t.at(0, 3)));
  EXPECT_EQ(t.at(0, 4), -std::numeric_limits<double>::infinity());
}

TEST(CsvTable, DropsTheCutLastLineOfAKilledProcess) {
  // "2,0.02,1.23" was cut from a longer line: whatever it holds, it is dropped.
  const Table t = parse_csv_table("tick,time_s,a,b\n0,0,1,2\n1,0.01,3,4\n2,0.02,1.23", "x.csv");
  EXPECT_EQ(t.row_count(), 2u);
  EXPECT_DOUBLE_EQ(t.at(1, 3), 4.0);
}

TEST(CsvTable, AnEmptyFileOrACutHeaderGivesATableWithoutColumns) {
  EXPECT_FALSE(parse_csv_table("", "x.csv").has_header());
  const Table cut = parse_csv_table("tick,time_s,ab", "x.csv");
  EXPECT_FALSE(cut.has_header());
  EXPECT_EQ(cut.row_count(), 0u);
}

// Each malformed input and the part of the message that must name it.
void expect_error(const std::string& text, const std::string& expected) {
  try {
    parse_csv_table(text, "/run/agent3.csv");
    FAIL() << "no error for: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    EXPECT_EQ(e.file(), "/run/agent3.csv");
  }
}

TEST(CsvTable, MalformedContentNamesFileAndLine) {
  expect_error("tick,time_s,a\n0,0,1\n1,0.1,x\n", "line 3: field 3 'x' is not a number");
  expect_error("tick,time_s,a\n0,0,1\n1,0.1\n", "line 3: 2 fields where the header has 3");
  expect_error("tick,time_s,a\n0,0,1\n\n", "line 3");
  expect_error("time_s,tick,a\n", "line 1: the header does not start with tick,time_s");
  expect_error("tick,time_s,a,a\n", "line 1: column 'a' repeats");
  expect_error("tick,time_s,a\n0,0,1\n0,0,1\n", "line 3: tick does not increase");
  expect_error("tick,time_s,a\n0.5,0,1\n", "line 2: tick");
  expect_error("tick,time_s,a\n0,0, 1\n", "line 2: field 3");
}

}  // namespace
}  // namespace nmg::results
