// advance() allocates nothing: operator new is counted (allocation_counter.hpp) over whole
// control periods of the averaged and the switching bridge (breaker event included, and the
// closing's whole 100 ms window measured), and with raw waveforms recorded.
#include <gtest/gtest.h>

#include "allocation_counter.hpp"
#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

long allocations_in_advance(inverter::BridgeModel bridge, std::int64_t step_ns, WaveformRequest waveforms = {}) {
  EmtPlantConfig c = test_config();
  c.bridge = bridge;
  c.emt_step_ns = step_ns;
  c.waveforms = std::move(waveforms);
  EmtPlantModel plant(c);
  apply_fixed_references(plant);
  run_for(plant, 0.05);
  plant.set_breaker(1, true);
  start_counting_allocations();
  for (int k = 0; k < 10; ++k) plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns);  // 111 ms
  const long allocations = stop_counting_allocations();
  EXPECT_EQ(plant.take_closing_measurements(false).size(), 1u);  // its window ran inside the count
  // Recording, it did sample: a row per step of the last period.
  if (plant.waveforms()) {
    EXPECT_EQ(plant.waveforms()->waveform_rows().size(), static_cast<std::size_t>(kControlPeriod_ns / step_ns) * 5);
  }
  return allocations;
}

TEST(NoAllocation, EmtPlantAdvanceDoesNotAllocate) {
  EXPECT_EQ(allocations_in_advance(inverter::BridgeModel::averaged, 20'000), 0);
  EXPECT_EQ(allocations_in_advance(inverter::BridgeModel::switching, 5'000), 0);
}

// Raw waveforms at every step, sampled into the rows reserved for one control period.
TEST(NoAllocation, EmtPlantAdvanceRecordingWaveformsDoesNotAllocate) {
  EXPECT_EQ(allocations_in_advance(inverter::BridgeModel::switching, 5'000, WaveformRequest{.nodes = {"13", "7.2"}}), 0);
}

}  // namespace
}  // namespace nmg::emt_plant::test
