// Each microgrid islanded (every breaker open), all seven inverters black-started at fixed
// references (omega nominal, V nominal, delta 0): after the transient each inverter's P equals
// its microgrid's load at the measured voltage, from the phasor power flow of the same island
// with constant-impedance loads; frequency is nominal; every PCC voltage is near nominal.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

// Soft-start-free black start: the voltage loop settles in ~20 ms (docs/inverter.md), the
// P filter (31.4 rad/s) in 5 / 31.4 = 0.16 s; 0.6 s leaves the filter at e^-19 of its step.
constexpr double kSettle_s = 0.6;
constexpr int kAverageCycles = 6;
// Both sides see the same capacitor voltages (the phasor answer's sources are the EMT's measured
// phasors), so what remains is the trapezoidal rule's warping ((w h)^2 / 12 = 5e-6 at 20 us),
// the DFT of a not-quite-settled state and the meter's filtered 120 Hz ripple, whose mean over
// whole cycles is exact up to the filter's slow tail: 0.5 % covers it with a margin.
constexpr double kPowerTolerance = 5e-3;
constexpr double kFrequencyTolerance_hz = 1e-3;  // fixed omega reference: the mean is nominal
constexpr double kPccBand_pu = 0.10;             // the band

// Negative-sequence regulation for the PCC band: gain 5 with Q 10 is the strongest setting
// measured stable in the joined 7-MG paper case (docs/inverter.md).
EmtPlantConfig regulating_negative_sequence() {
  EmtPlantConfig c = test_config();
  c.inverter.control.negative_sequence_gain = 5.0;
  c.inverter.control.negative_sequence_quality = 10.0;
  return c;
}

class IslandedMicrogrids : public ::testing::Test {
 protected:
  static EmtPlantConfig config() { return test_config(); }
  template <class Suite>
  static void set_up() {
    plant_ = std::make_unique<EmtPlantModel>(Suite::config());
    apply_fixed_references(*plant_);
    run_for(*plant_, kSettle_s);
    averages_ = std::make_unique<std::map<std::uint16_t, IbrAverages>>(average_over_cycles(*plant_, kAverageCycles));
  }
  static void SetUpTestSuite() { set_up<IslandedMicrogrids>(); }
  static void TearDownTestSuite() {
    averages_.reset();
    plant_.reset();
  }
  static std::unique_ptr<EmtPlantModel> plant_;
  static std::unique_ptr<std::map<std::uint16_t, IbrAverages>> averages_;
};
std::unique_ptr<EmtPlantModel> IslandedMicrogrids::plant_;
std::unique_ptr<std::map<std::uint16_t, IbrAverages>> IslandedMicrogrids::averages_;

// The same islands with the inverters regulating the negative sequence of their voltage.
class IslandedMicrogridsRegulatingNegativeSequence : public IslandedMicrogrids {
 public:
  static EmtPlantConfig config() { return regulating_negative_sequence(); }
  static void SetUpTestSuite() { set_up<IslandedMicrogridsRegulatingNegativeSequence>(); }
};

void expect_inverter_power_equals_the_phasor_answer(const EmtPlantModel& plant,
                                                    const std::map<std::uint16_t, IbrAverages>& averages) {
  const PhasorAnswer answer = phasor_answer(plant, averages);
  for (const IbrPlacement& p : plant.ibrs()) {
    const IbrAverages& a = averages.at(p.ibr_id);
    const double phasor_w = answer.p_w.at(p.ibr_id);
    const Phasors3 seq = sequence_components(a.capacitor_v);
    std::cout << "[ measured ] ibr" << p.ibr_id << " (" << p.microgrid << "): P " << a.p_w / 1e3 << " kW, phasor "
              << phasor_w / 1e3 << " kW, rel " << (a.p_w - phasor_w) / phasor_w << "; capacitor V1 "
              << std::abs(seq[1]) << " V peak (V* " << plant.inverter(p.ibr_id).params().rating.v_peak_v()
              << "), V2/V1 " << std::abs(seq[2]) / std::abs(seq[1]) << "\n";
    EXPECT_NEAR(a.p_w, phasor_w, kPowerTolerance * phasor_w) << "ibr" << p.ibr_id;
  }
}

TEST_F(IslandedMicrogrids, InverterPowerEqualsTheIslandsLoadFromThePhasorPowerFlow) {
  expect_inverter_power_equals_the_phasor_answer(*plant_, *averages_);
}

TEST_F(IslandedMicrogridsRegulatingNegativeSequence, InverterPowerEqualsTheIslandsLoadFromThePhasorPowerFlow) {
  expect_inverter_power_equals_the_phasor_answer(*plant_, *averages_);
}

TEST_F(IslandedMicrogrids, FrequencyIsNominal) {
  for (const IbrPlacement& p : plant_->ibrs()) {
    const IbrAverages& a = averages_->at(p.ibr_id);
    std::cout << "[ measured ] ibr" << p.ibr_id << " mean f - 60 Hz " << a.f_hz - 60.0 << " Hz, range "
              << a.f_min_hz - 60.0 << " .. " << a.f_max_hz - 60.0 << " Hz (tolerance on the mean 1e-3 Hz)\n";
    EXPECT_NEAR(a.f_hz, 60.0, kFrequencyTolerance_hz);
  }
}

// Only with negative-sequence regulation: the default dq voltage loop holds the positive
// sequence alone, and the single-phase loads of the IEEE 123 MGs leave 9.5-10.5 % negative
// sequence at mg1, mg2 and mg5, one phase up to 12.4 % off nominal (docs/inverter.md).
TEST_F(IslandedMicrogridsRegulatingNegativeSequence, EveryPccVoltageIsWithinTenPercentOfNominal) {
  const double nominal_peak_v = std::numbers::sqrt2 * 4160.0 / std::sqrt(3.0);
  for (const IbrPlacement& p : plant_->ibrs()) {
    double worst = 0.0;
    for (const std::complex<double>& v : averages_->at(p.ibr_id).pcc_v)
      worst = std::max(worst, std::abs(std::abs(v) / nominal_peak_v - 1.0));
    report("ibr" + std::to_string(p.ibr_id) + " PCC " + plant_->slot(p.ibr_id).pcc_bus + " worst phase deviation, pu",
           worst, "0.10");
    EXPECT_LT(worst, kPccBand_pu) << "ibr" << p.ibr_id;
  }
}

TEST_F(IslandedMicrogrids, RecordsFiveColumnsPerIbr) {
  const std::vector<std::string> cols = plant_->record_columns();
  ASSERT_EQ(cols.size(), 35u);
  EXPECT_EQ(cols[0], "ibr1_p_w");
  EXPECT_EQ(cols[3], "ibr1_f_hz");
  EXPECT_EQ(cols[34], "ibr7_theta_rad");
  std::vector<double> values;
  plant_->record_values(values);
  ASSERT_EQ(values.size(), cols.size());
  EXPECT_EQ(values[0], plant_->measure(1).p_w);
}

}  // namespace
}  // namespace nmg::emt_plant::test
