// Config validation and the plant's error paths: bad steps, ids, commands, advance spans.
#include <gtest/gtest.h>

#include <limits>

#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

TEST(EmtPlantConfig, EmtStepMustDivideTheControlPeriod) {
  EmtPlantConfig c = test_config();
  c.emt_step_ns = 30'000;  // 11.1 ms / 30 us = 370 exactly: fine
  EXPECT_NO_THROW(c.validate());
  c.emt_step_ns = 40'000;  // 277.5 steps
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(EmtPlantConfig, RejectsTwoIbrsInOneMicrogridAndUnknownNames) {
  EmtPlantConfig c = test_config();
  c.ibrs.push_back({8, "mg1"});
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = test_config();
  c.ibrs[0].microgrid = "mg9";
  EXPECT_THROW(c.validate(), std::out_of_range);
  c = test_config();
  c.breaker_ids[0] = "13-19";
  EXPECT_THROW(c.validate(), std::out_of_range);
}

TEST(EmtPlantModel, ErrorsAreClear) {
  EmtPlantConfig c = test_config();
  c.ibrs = {{1, "mg1"}};  // the other islands stay dead (not singular: loads and ppm resistors)
  EmtPlantModel plant(c);
  EXPECT_THROW(plant.set_breaker(0, true), std::out_of_range);
  EXPECT_THROW(plant.set_breaker(7, true), std::out_of_range);
  EXPECT_THROW(plant.measure(2), std::out_of_range);
  EXPECT_THROW(plant.apply_command({.ibr_id = 1, .omega_rad_s = std::numeric_limits<double>::quiet_NaN()}),
               std::invalid_argument);
  EXPECT_THROW(plant.advance(5, kControlPeriod_ns), std::invalid_argument);   // not the model's time
  EXPECT_THROW(plant.advance(0, 30'000), std::invalid_argument);             // 1.5 steps
  EXPECT_NO_THROW(plant.advance(0, kControlPeriod_ns));
  EXPECT_EQ(plant.time_ns(), kControlPeriod_ns);
  EXPECT_EQ(plant.simulation().step_index(), 555);
}

TEST(EmtPlantModel, AFloatingNodeIsASingularMatrixError) {
  EmtPlantConfig c = test_config();
  c.slot.ppm_antifloat = 0.0;  // the 480 V deltas of the slots without an IBR float
  c.ibrs = {{1, "mg1"}};
  try {
    EmtPlantModel plant(c);
    FAIL() << "expected EmtPlantError";
  } catch (const EmtPlantError& e) {
    std::cout << "[ message  ] " << e.what() << "\n";
    EXPECT_NE(std::string(e.what()).find("EMT plant"), std::string::npos);
  }
}

}  // namespace
}  // namespace nmg::emt_plant::test
