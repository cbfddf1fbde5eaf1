#pragma once
// Console output of Google Benchmark that also keeps each benchmark's real time, so that the
// bench can print ratios measured in one run: the median over repetitions when there are any,
// else the single run. Keyed by the run name ("BM_Step/20" for arguments).
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace nmg::bench {

class BenchTimes : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const std::string name = r.run_name.str();
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (median || (r.run_type == Run::RT_Iteration && !has_median_[name])) time_[name] = r.GetAdjustedRealTime();
      if (median) has_median_[name] = true;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  // In the benchmark's own time unit; 0 if it did not run (filtered out).
  double time(const std::string& name) const {
    const auto it = time_.find(name);
    return it == time_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> time_;
  std::map<std::string, bool> has_median_;
};

}  // namespace nmg::bench
