#include "nmg/results/number_text.h"

#include <cstdio>

namespace nmg::results {

std::string round_trip_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

std::string short_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

std::string time_text(double time_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6f", time_s);
  return buf;
}

}  // namespace nmg::results
