#pragma once
// Anything that contributes columns to a process's time-series file.
#include <string>
#include <vector>

namespace nmg::sim {

class Recordable {
 public:
  virtual ~Recordable() = default;
  virtual std::vector<std::string> record_columns() const = 0;
  // Appends exactly record_columns().size() values.
  virtual void record_values(std::vector<double>& out) const = 0;
};

}  // namespace nmg::sim
