// The second NMG's plant (IEEE 34 as four microgrids, configs/ieee34/nmg4_layout.yaml): each
// microgrid islanded, its inverter black-started at fixed references. The EMT against a second
// method, as islanded_microgrid_test.cpp does for IEEE 123: each inverter's P equals the phasor
// power flow of the same island (24.9 kV lines up to 48 kft long, regulators at neutral, a
// 4.16 kV branch) with each inverter replaced by its measured voltage behind L_g.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <numbers>

#include "nmg/scenario/layout_loader.h"
#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

constexpr double kSettle_s = 0.6;          // as for IEEE 123: the P filter at e^-19 of its step
constexpr int kAverageCycles = 6;
constexpr double kPowerTolerance = 5e-3;   // as for IEEE 123 (islanded_microgrid_test.cpp)
constexpr double kFrequencyTolerance_hz = 1e-3;
constexpr double kPccBand_pu = 0.05;       // on V1: measured -2.3 .. +2.4 % (the transformer's drop, mg2's capacitors)

// As configs/ieee34_nmg4.yaml builds it: the feeder file, its layout, both regulators at neutral.
EmtPlantConfig ieee34_config() {
  EmtPlantConfig c;
  c.feeder_master_file = std::filesystem::path(NMG_SOURCE_DIR) / "configs" / "ieee34" / "ieee34Mod1.dss";
  c.regulator_taps = {{"creg1a", 0}, {"creg1b", 0}, {"creg1c", 0}, {"creg2a", 0}, {"creg2b", 0}, {"creg2c", 0}};
  c.use_layout(load_nmg_layout(std::string(NMG_SOURCE_DIR) + "/configs/ieee34/nmg4_layout.yaml"));
  return c;
}

class Ieee34Islands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    plant_ = std::make_unique<EmtPlantModel>(ieee34_config());
    apply_fixed_references(*plant_);
    run_for(*plant_, kSettle_s);
    averages_ = std::make_unique<std::map<std::uint16_t, IbrAverages>>(average_over_cycles(*plant_, kAverageCycles));
  }
  static void TearDownTestSuite() {
    averages_.reset();
    plant_.reset();
  }
  static std::unique_ptr<EmtPlantModel> plant_;
  static std::unique_ptr<std::map<std::uint16_t, IbrAverages>> averages_;
};
std::unique_ptr<EmtPlantModel> Ieee34Islands::plant_;
std::unique_ptr<std::map<std::uint16_t, IbrAverages>> Ieee34Islands::averages_;

TEST_F(Ieee34Islands, InverterPowerEqualsTheIslandsLoadFromThePhasorPowerFlow) {
  const PhasorAnswer answer = phasor_answer(*plant_, *averages_, {}, ieee34_config());
  ASSERT_EQ(plant_->ibrs().size(), 4u);
  for (const IbrPlacement& p : plant_->ibrs()) {
    const double emt_w = averages_->at(p.ibr_id).p_w, phasor_w = answer.p_w.at(p.ibr_id);
    report("ibr" + std::to_string(p.ibr_id) + " (" + p.microgrid + ") P, kW: EMT " + std::to_string(emt_w / 1e3) +
               ", phasor; relative difference",
           (emt_w - phasor_w) / phasor_w, "5e-3");
    EXPECT_NEAR(emt_w, phasor_w, kPowerTolerance * phasor_w) << "ibr" << p.ibr_id;
  }
}

// The inverter's voltage loop holds the positive sequence (negative-sequence regulation is off,
// as in the scenario): V1 at each PCC near its bus's nominal voltage, whatever the unbalance.
TEST_F(Ieee34Islands, FrequencyIsNominalAndEveryPccsPositiveSequenceNearItsOwnVoltage) {
  const EmtPlantConfig config = ieee34_config();
  for (const IbrPlacement& p : plant_->ibrs()) {
    const IbrAverages& a = averages_->at(p.ibr_id);
    EXPECT_NEAR(a.f_hz, 60.0, kFrequencyTolerance_hz) << "ibr" << p.ibr_id;
    // 24.9 kV buses, and 890 on the 4.16 kV branch: each slot's transformer is rated for its bus.
    const double nominal_peak_v = std::numbers::sqrt2 * 1e3 * config.layout.microgrid(p.microgrid).transformer.hv_kv /
                                  std::numbers::sqrt3;
    const Phasors3 seq = sequence_components(a.pcc_v);
    double worst = 0.0;
    for (const std::complex<double>& v : a.pcc_v) worst = std::max(worst, std::abs(std::abs(v) / nominal_peak_v - 1.0));
    const std::string who = "ibr" + std::to_string(p.ibr_id) + " PCC " + plant_->slot(p.ibr_id).pcc_bus;
    report(who + " V1 - 1, pu", std::abs(seq[1]) / nominal_peak_v - 1.0, "0.05");
    report(who + " worst phase deviation, pu (not asserted)", worst, "-");
    EXPECT_NEAR(std::abs(seq[1]) / nominal_peak_v, 1.0, kPccBand_pu) << "ibr" << p.ibr_id;
  }
}

}  // namespace
}  // namespace nmg::emt_plant::test
