#include "nmg/sim/short_measurement.h"

#include <cmath>
#include <cstdio>

namespace nmg::sim {

std::string short_summary(const ShortMeasurement& m) {
  std::string peak, rms;
  char buf[64];
  for (std::size_t p = 0; p < 3; ++p) {
    if (std::isnan(m.peak_current_a[p])) continue;
    std::snprintf(buf, sizeof buf, " %c %.0f A", "abc"[p], m.peak_current_a[p]);
    peak += buf;
    std::snprintf(buf, sizeof buf, " %c %.0f A", "abc"[p], m.rms_current_a[p]);
    rms += buf;
  }
  std::string out = "fault current peak" + peak + "; rms" + rms + " (last cycle)";
  if (!std::isnan(m.ibr_peak_current_pu)) {
    std::snprintf(buf, sizeof buf, "; IBR peak %.2f pu (ibr%u)", m.ibr_peak_current_pu, static_cast<unsigned>(m.ibr_id));
    out += buf;
  }
  if (!std::isnan(m.ibr_rms_current_pu)) {
    std::snprintf(buf, sizeof buf, "; IBR rms %.2f pu (ibr%u)", m.ibr_rms_current_pu, static_cast<unsigned>(m.ibr_rms_id));
    out += buf;
  }
  return out;
}

}  // namespace nmg::sim
