#pragma once
// Measures each short while it is on (sim::ShortMeasurement): the peak and the last-cycle
// RMS of each faulted phase's current, and the largest converter-side current of any
// inverter in pu of its rated peak. Buffers are sized at construction: after_step does not
// allocate.
#include <cstdint>
#include <vector>

#include "nmg/emt/types.hpp"
#include "nmg/emt_plant/short_circuit.hpp"
#include "nmg/sim/short_measurement.h"

namespace nmg::emt_plant {

struct BridgeCurrent {
  std::uint16_t ibr_id = 0;
  const emt::Vec<3>* current_a = nullptr;  // the bridge branch's, after each step
  double rated_peak_a = 0.0;
};

class ShortCircuitMonitor {
 public:
  ShortCircuitMonitor(const ShortCircuits& shorts, std::vector<BridgeCurrent> bridges, int samples_per_cycle);

  void after_step();
  // Figures of short k so far (all of them once it has cleared).
  const sim::ShortMeasurement& measurement(std::size_t k) const { return records_.at(k).m; }

 private:
  struct Record {
    sim::ShortMeasurement m;
    std::vector<double> squares;      // per phase, one cycle of i^2, a ring
    std::vector<double> ibr_squares;  // per inverter and phase, the same
    std::size_t next = 0;
    std::int64_t samples = 0;
    bool was_active = false;
  };
  void start(Record& r) const;
  void sample(std::size_t k, Record& r);
  void finish(Record& r) const;

  const ShortCircuits& shorts_;
  std::vector<BridgeCurrent> bridges_;
  std::size_t cycle_;
  std::vector<Record> records_;
};

}  // namespace nmg::emt_plant
