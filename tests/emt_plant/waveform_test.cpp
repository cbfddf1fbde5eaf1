// Raw waveforms on request (plant.emt.waveforms): the recorder samples the EMT's own node
// voltages on its step grid, and what it records is the physics: the fundamental of a
// recorded feeder bus matches the independent phasor power flow of the same islands.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <vector>

#include "nmg/emt/phasor.hpp"
#include "plant_test_support.hpp"

namespace nmg::emt_plant::test {
namespace {

constexpr double kSettle_s = 0.6;  // as the islanded suite: the P filter at e^-19 of its step
constexpr int kEveryNSteps = 2;
// 3 cycles of 60 Hz in one advance: 2500 steps of 20 us.
constexpr std::int64_t kThreeCycles_ns = 50'000'000;
// The same two answers the islanded suite compares powers with (0.5 %); a node voltage is
// closer still, since it carries no meter filter.
constexpr double kVoltageTolerance = 5e-3;

EmtPlantConfig with_waveforms() {
  EmtPlantConfig c = test_config();
  c.waveforms.nodes = {"13", "7.2"};
  c.waveforms.every_n_steps = kEveryNSteps;
  return c;
}

TEST(Waveforms, RecordTheRequestedNodesOnTheirStepGridAndMatchThePhasorPowerFlow) {
  EmtPlantModel plant(with_waveforms());
  apply_fixed_references(plant);
  run_for(plant, kSettle_s);
  const auto averages = average_over_cycles(plant, 6);
  const PhasorAnswer answer = phasor_answer(plant, averages);

  const sim::WaveformSource* source = plant.waveforms();
  ASSERT_NE(source, nullptr);
  const std::vector<std::string> expected_columns{"v_13.1", "v_13.2", "v_13.3", "v_7.2"};
  ASSERT_EQ(source->waveform_columns(), expected_columns);

  // Start on an even step, so that the last step of the 3 cycles is sampled too.
  const std::int64_t step_ns = std::llround(plant.simulation().step_s() * 1e9);
  if (plant.simulation().step_index() % kEveryNSteps != 0) plant.advance(plant.time_ns(), plant.time_ns() + step_ns);
  const std::int64_t t0 = plant.time_ns();
  plant.advance(t0, t0 + kThreeCycles_ns);
  const std::span<const double> rows = source->waveform_rows();
  const std::size_t width = 1 + expected_columns.size();
  const double step_s = plant.simulation().step_s();
  const std::size_t steps = static_cast<std::size_t>(std::llround(kThreeCycles_ns * 1e-9 / step_s));
  ASSERT_EQ(rows.size(), steps / kEveryNSteps * width);
  // On the grid of every second step, and the last row is the solution the plant ends on.
  for (std::size_t at = 0; at < rows.size(); at += width) {
    const double steps_in = rows[at] / step_s;
    ASSERT_NEAR(steps_in, std::round(steps_in), 1e-6);
    ASSERT_EQ(std::llround(steps_in) % kEveryNSteps, 0);
  }
  const emt::Simulation& sim = plant.simulation();
  const std::size_t last = rows.size() - width;
  EXPECT_DOUBLE_EQ(rows[last], sim.time_s());
  EXPECT_EQ(rows[last + 1], sim.node_voltage_v(plant.circuit().node("13", 1)));
  EXPECT_EQ(rows[last + 4], sim.node_voltage_v(plant.circuit().node("7", 2)));

  // Fundamental of each recorded channel over the 3 cycles against the phasor power flow.
  const std::vector<std::pair<std::string, int>> nodes{{"13", 1}, {"13", 2}, {"13", 3}, {"7", 2}};
  for (std::size_t c = 0; c < nodes.size(); ++c) {
    std::vector<double> samples;
    for (std::size_t at = 0; at < rows.size(); at += width) samples.push_back(rows[at + 1 + c]);
    const std::complex<double> v = emt::fundamental_phasor(samples, rows[0], step_s * kEveryNSteps, 60.0);
    const double phasor_rms = std::abs(answer.flow.at(nodes[c].first, nodes[c].second).v_volt);
    const double emt_rms = std::abs(v) / std::numbers::sqrt2;
    report(expected_columns[c] + " EMT fundamental rms / phasor rms - 1", emt_rms / phasor_rms - 1.0, "5e-3");
    EXPECT_NEAR(emt_rms, phasor_rms, kVoltageTolerance * phasor_rms) << expected_columns[c];
  }
}

TEST(Waveforms, AnUnknownBusOrPhaseIsNamedWithItsPlaceInTheList) {
  EmtPlantConfig c = test_config();
  c.waveforms.nodes = {"13", "no_such_bus"};
  try {
    EmtPlantModel plant(c);
    FAIL() << "no error";
  } catch (const WaveformNodeError& e) {
    EXPECT_EQ(e.index, 1u);
    EXPECT_NE(std::string(e.what()).find("no_such_bus"), std::string::npos) << e.what();
  }
  c.waveforms.nodes = {"13.4"};
  EXPECT_THROW(EmtPlantModel{c}, WaveformNodeError);
}

TEST(Waveforms, NoneAreRecordedUnlessRequested) {
  EmtPlantModel plant(test_config());
  EXPECT_EQ(plant.waveforms(), nullptr);
}

}  // namespace
}  // namespace nmg::emt_plant::test
