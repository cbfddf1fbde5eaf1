#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "nmg/results/csv_table.h"
#include "nmg/results/fig6_data.h"
#include "synthetic_run.h"

namespace nmg::results {
namespace {

using testing::series;

Table written(const Table& plant, const std::vector<std::string>& columns, std::size_t max_rows) {
  std::ostringstream out;
  write_fig6_data(out, plant, columns, max_rows);
  // fig6.csv has no tick column; give it one so that it reads back as a Table.
  std::istringstream in(out.str());
  std::ostringstream with_ticks;
  std::string line;
  std::getline(in, line);
  with_ticks << "tick," << line << '\n';
  for (int k = 0; std::getline(in, line); ++k) with_ticks << k << ',' << line << '\n';
  return parse_csv_table(with_ticks.str(), "fig6.csv");
}

// A slow sine on a, a line on b, and one tick of spike on a at row `spike`.
Table long_plant(std::size_t rows, std::size_t spike) {
  std::vector<std::vector<double>> values;
  for (std::size_t r = 0; r < rows; ++r) {
    const double a = std::sin(1e-3 * static_cast<double>(r)) + (r == spike ? 50.0 : 0.0);
    values.push_back({a, 2.0 * static_cast<double>(r), -1.0});
  }
  return series({"a", "b", "unused"}, values, 0.0111);
}

TEST(Fig6Data, AShortRunIsCopiedAsRecorded) {
  const Table plant = long_plant(300, 7);
  const Table f = written(plant, {"b", "a"}, 300);
  ASSERT_EQ(f.row_count(), 300u);
  ASSERT_EQ(f.columns(), (std::vector<std::string>{"tick", "time_s", "b", "a"}));
  for (std::size_t r = 0; r < 300; ++r) {
    EXPECT_NEAR(f.time_s(r), plant.time_s(r), 5e-7);  // %.6f, as plant.csv has it
    EXPECT_EQ(f.at(r, 2), plant.at(r, 3));  // exactly: %.17g round-trips
    EXPECT_EQ(f.at(r, 3), plant.at(r, 2));
  }
}

TEST(Fig6Data, ALongRunIsItsEnvelopeWithinTheRowBudget) {
  const std::size_t rows = 100'000, spike = 54'321, max_rows = 4000;
  const Table plant = long_plant(rows, spike);
  const Table f = written(plant, {"a", "b"}, max_rows);
  ASSERT_EQ(f.row_count(), max_rows);
  // The run's ends and extremes survive: first and last time, the one-tick spike, b's range.
  EXPECT_NEAR(f.time_s(0), plant.time_s(0), 5e-7);
  EXPECT_NEAR(f.time_s(max_rows - 1), plant.time_s(rows - 1), 5e-7);
  double a_max = -1e9, b_min = 1e9, b_max = -1e9;
  for (std::size_t r = 0; r < f.row_count(); ++r) {
    a_max = std::max(a_max, f.at(r, 2));
    b_min = std::min(b_min, f.at(r, 3));
    b_max = std::max(b_max, f.at(r, 3));
  }
  EXPECT_EQ(a_max, plant.at(spike, 2));
  EXPECT_EQ(b_min, 0.0);
  EXPECT_EQ(b_max, 2.0 * (rows - 1));
  // Each bucket's pair brackets every recorded value of its time span (b rises: min first, max last).
  for (std::size_t r = 0; r + 1 < f.row_count(); r += 2) {
    EXPECT_LE(f.at(r, 3), f.at(r + 1, 3));
    EXPECT_EQ(f.at(r, 3), 2.0 * std::round(f.time_s(r) / 0.0111));
  }
}

TEST(Fig6Data, AMissingColumnIsAnError) {
  EXPECT_THROW(written(long_plant(10, 0), {"nope"}, 100), std::invalid_argument);
}

}  // namespace
}  // namespace nmg::results
