#pragma once
// IEEE 123-bus line configuration 1 (overhead, 4-wire, reduced to 3x3). Z in ohm/mile
// from the IEEE PES feeder document; C from linecode.1 of the shipped
// IEEELineCodes.DSS (nF/kft, converted to F/mile).

#include "nmg/emt/types.hpp"

namespace nmg::emt::test {

inline Mat<3> config1_r_ohm_per_mile() {
  Mat<3> r;
  r << 0.4576, 0.1560, 0.1535, 0.1560, 0.4666, 0.1580, 0.1535, 0.1580, 0.4615;
  return r;
}

inline Mat<3> config1_x_ohm_per_mile() {
  Mat<3> x;
  x << 1.0780, 0.5017, 0.3849, 0.5017, 1.0482, 0.4236, 0.3849, 0.4236, 1.0651;
  return x;
}

inline Mat<3> config1_c_f_per_mile() {
  Mat<3> c;
  c << 2.851710072, -0.920293787, -0.350755566, -0.920293787, 3.004631862, -0.585011253, -0.350755566, -0.585011253,
      2.71134756;
  return c * (5.28 * 1e-9);
}

}  // namespace nmg::emt::test
