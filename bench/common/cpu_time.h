#pragma once
// Time for ratios measured on a shared machine: the calling thread's CPU time, which does not
// count the time the thread waited for a core (the other jobs' load), and the median of rounds.
#include <algorithm>
#include <ctime>
#include <vector>

namespace nmg::bench {

inline double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Mean CPU time per call of f, in microseconds.
template <class F>
double cpu_microseconds_per_call(F&& f, int calls) {
  const double t0 = thread_cpu_s();
  for (int k = 0; k < calls; ++k) f();
  return (thread_cpu_s() - t0) / calls * 1e6;
}

inline double median_of(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace nmg::bench
