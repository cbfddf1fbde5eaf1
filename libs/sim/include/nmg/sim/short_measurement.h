#pragma once
// What a plant model measured during one electrical short (docs/faults.md, "Electrical
// faults"): the fault current and what the inverters gave to it. The plant core puts it
// in the detail of the short's `short_cleared` event.
#include <array>
#include <cstdint>
#include <limits>
#include <string>

namespace nmg::sim {

struct ShortMeasurement {
  static constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();
  // Per phase a, b, c into the fault; NaN for a phase not faulted.
  std::array<double, 3> peak_current_a{kNotMeasured, kNotMeasured, kNotMeasured};
  std::array<double, 3> rms_current_a{kNotMeasured, kNotMeasured, kNotMeasured};  // last cycle before clearing
  // The largest bridge (converter-side) current of any inverter while the short was on,
  // in pu of its rated peak current: what the current limit held.
  double ibr_peak_current_pu = kNotMeasured;
  std::uint16_t ibr_id = 0;  // whose it was
  // The largest RMS of any inverter's converter-side phase current over the last cycle
  // before clearing, in pu of its rated RMS current, and whose it was.
  double ibr_rms_current_pu = kNotMeasured;
  std::uint16_t ibr_rms_id = 0;
};

// "fault current peak a 1234 A; rms a 567 A (last cycle); IBR peak 1.21 pu (ibr4); IBR rms
// 1.18 pu (ibr4)".
std::string short_summary(const ShortMeasurement& m);

}  // namespace nmg::sim
