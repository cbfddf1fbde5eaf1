#pragma once
// Small synthetic inputs for the results tests: tables built in memory and
// run folders written to a temporary directory.
#include <cstdint>
#include <string>
#include <vector>

#include "nmg/results/run_tables.h"
#include "nmg/scenario/scenario.h"

namespace nmg::results::testing {

// A table with tick,time_s prepended: row k gets tick = k and time_s = k * step_s.
Table series(const std::vector<std::string>& columns, const std::vector<std::vector<double>>& values,
             double step_s = 0.5, const std::string& source = "plant.csv");

// A scenario with IBRs 1..n_ibrs (named IBR<i>) and breakers 1..n_breakers (named BRK<b>).
Scenario scenario(int n_ibrs, int n_breakers, const std::string& name = "synthetic");

// A fresh, empty folder under the system's temporary directory, removed
// with everything in it when the object goes.
class TempDir {
 public:
  explicit TempDir(const std::string& name);
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};
void write_text(const std::string& path, const std::string& text);

}  // namespace nmg::results::testing
