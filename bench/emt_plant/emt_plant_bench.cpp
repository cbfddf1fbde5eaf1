// EMT plant alone, fixed references (omega nominal, V nominal, delta 0), black start:
//  1. wall time of `seconds` simulated (default 10) with the averaged bridge at 20 us (goal
//     <= 5 s) and the switching bridge at 5 us, as real-time factors;
//  2. the EMT step with 7 inverters as a ratio to one bare klu_solve of the same matrix;
//  3. the step that applies or clears a short against an ordinary step.
// Usage: nmg_emt_plant_bench [seconds]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <vector>

#include "nmg/emt_plant/emt_plant_model.hpp"
#include "klu_bench_cases.h"

namespace nmg::emt_plant::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int64_t kControlPeriod_ns = 11'100'000;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

EmtPlantConfig config(inverter::BridgeModel bridge, std::int64_t step_ns) {
  EmtPlantConfig c;
  c.feeder_master_file = std::filesystem::path(NMG_SOURCE_DIR) / "configs/ieee123/IEEE123Master.dss";
  c.bridge = bridge;
  c.emt_step_ns = step_ns;
  return c;
}

void fixed_references(EmtPlantModel& plant) {
  for (const IbrPlacement& p : plant.ibrs())
    plant.apply_command({.ibr_id = p.ibr_id,
                         .omega_rad_s = plant.inverter(p.ibr_id).params().rating.omega_rad_s(),
                         .v_peak_v = plant.inverter(p.ibr_id).params().rating.v_peak_v(),
                         .delta_rad = 0.0});
}

// Whole control periods covering `seconds`; returns the wall time of the stepping alone.
double run_periods(EmtPlantModel& plant, double seconds) {
  const auto periods = static_cast<std::int64_t>(std::ceil(seconds * 1e9 / kControlPeriod_ns));
  const Clock::time_point t0 = Clock::now();
  for (std::int64_t k = 0; k < periods; ++k) plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns);
  return seconds_since(t0);
}

void real_time_case(const char* name, inverter::BridgeModel bridge, std::int64_t step_ns, double seconds) {
  const Clock::time_point t0 = Clock::now();
  EmtPlantModel plant(config(bridge, step_ns));
  const double build_s = seconds_since(t0);
  fixed_references(plant);
  const double wall_s = run_periods(plant, seconds);
  const double simulated_s = static_cast<double>(plant.time_ns()) * 1e-9;
  std::printf("%-10s h = %2lld us: %.3f s simulated in %.3f s wall (build %.3f s): real-time factor %.3f, %.2f us/step\n",
              name, static_cast<long long>(step_ns / 1000), simulated_s, wall_s, build_s, wall_s / simulated_s,
              wall_s / static_cast<double>(plant.simulation().step_index()) * 1e6);
}

void step_ratio_case() {
  EmtPlantModel plant(config(inverter::BridgeModel::averaged, 20'000));
  fixed_references(plant);
  run_periods(plant, 0.2);  // past the black start
  constexpr int kPeriods = 100;  // 55'500 steps
  const double step_us = run_periods(plant, kPeriods * kControlPeriod_ns * 1e-9) / (kPeriods * 555.0) * 1e6;

  // The same matrix alone, with its own factors; the rhs copy is in the time, as in bench/feeder.
  nmg::bench::BareKlu klu(plant.simulation(), 1e-14);
  constexpr int kSolves = 50'000;
  double sink = 0.0;
  const Clock::time_point t0 = Clock::now();
  for (int k = 0; k < kSolves; ++k) sink += klu.solve()[0];
  const double solve_us = seconds_since(t0) / kSolves * 1e6;
  std::printf("7 inverters, averaged 20 us: EMT step %.2f us, bare klu_solve %.2f us (%d unknowns, %zu nonzeros): "
              "ratio %.2f%s\n",
              step_us, solve_us, plant.simulation().stats().unknowns, plant.simulation().stats().nonzeros,
              step_us / solve_us, sink == 12345.678 ? " " : "");
}

// Issue 13: the step that applies or clears a short (restamp, numeric refactorization and the
// critical damping adjustment's two half steps) against an ordinary step of the same plant.
// Twenty SLG shorts at twenty buses, each on for 1 ms, staggered 2 ms apart: 40 switching
// steps among 4000, each step timed alone.
void fault_event_case() {
  EmtPlantConfig c = config(inverter::BridgeModel::averaged, 20'000);
  const char* buses[] = {"13", "18", "21", "23", "25", "28", "29", "30", "35", "40",
                         "42", "44", "47", "49", "50", "52", "53", "54", "55", "57"};
  constexpr std::int64_t kFirst_ns = 220'000'000;  // after the 0.2 s of black start below
  for (std::size_t k = 0; k < std::size(buses); ++k) {
    const std::int64_t on = kFirst_ns + static_cast<std::int64_t>(k) * 2'000'000;
    c.shorts.push_back({.bus = buses[k], .phases = {true, false, false}, .grounded = true, .r_ohm = 0.1,
                        .r_ground_ohm = 0.0, .on_ns = on, .off_ns = on + 1'000'000});
  }
  EmtPlantModel plant(c);
  fixed_references(plant);
  run_periods(plant, 0.2);
  while (plant.time_ns() < kFirst_ns - 20'000) plant.advance(plant.time_ns(), plant.time_ns() + 20'000);
  std::vector<double> event_us, normal_us;
  for (int k = 0; k < 4000; ++k) {
    const std::int64_t t = plant.time_ns();
    const bool event = t >= kFirst_ns && t < kFirst_ns + 40'000'000 && (t - kFirst_ns) % 1'000'000 == 0;
    const Clock::time_point t0 = Clock::now();
    plant.advance(t, t + 20'000);
    (event ? event_us : normal_us).push_back(seconds_since(t0) * 1e6);
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double e = median(event_us), n = median(normal_us);
  std::printf("short applied or cleared (%zu events): step %.2f us, ordinary step %.2f us: ratio %.2f\n",
              event_us.size(), e, n, e / n);
}

}  // namespace
}  // namespace nmg::emt_plant::bench

int main(int argc, char** argv) {
  using namespace nmg::emt_plant::bench;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  step_ratio_case();
  fault_event_case();
  real_time_case("averaged", nmg::inverter::BridgeModel::averaged, 20'000, seconds);
  real_time_case("switching", nmg::inverter::BridgeModel::switching, 5'000, seconds);
  return 0;
}
