#include "synthetic_run.h"

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace nmg::results::testing {

Table series(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& values,
             double step_s, const std::string& source) {
  std::vector<std::string> all{"tick", "time_s"};
  all.insert(all.end(), columns.begin(), columns.end());
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; k < values.size(); ++k) {
    std::vector<double> row{static_cast<double>(k), static_cast<double>(k) * step_s};
    row.insert(row.end(), values[k].begin(), values[k].end());
    rows.push_back(row);
  }
  return Table(source, all, rows);
}

Scenario scenario(int n_ibrs, int n_breakers, const std::string& name) {
  Scenario s;
  s.name = name;
  for (int i = 1; i <= n_ibrs; ++i) {
    IbrConfig c;
    c.id = static_cast<std::uint16_t>(i);
    c.name = "IBR" + std::to_string(i);
    c.mg = c.id;
    s.ibrs.push_back(c);
  }
  for (int b = 1; b <= n_breakers; ++b) {
    BreakerConfig c;
    c.id = static_cast<std::uint16_t>(b);
    c.name = "BRK" + std::to_string(b);
    c.mg_a = c.id;
    c.mg_b = static_cast<std::uint16_t>(b + 1);
    s.breakers.push_back(c);
  }
  return s;
}

TempDir::TempDir(const std::string& name) {
  // The pid keeps concurrent test processes (ctest -j) apart.
  const auto dir = std::filesystem::temp_directory_path() /
                   ("nmg_results_test_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  path_ = dir.string();
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

}  // namespace nmg::results::testing
