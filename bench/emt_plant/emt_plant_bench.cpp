// EMT plant alone, fixed references (omega nominal, V nominal, delta 0), black start:
//  1. the EMT step with 7 inverters (averaged 20 us, switching 5 us) as a ratio to one bare
//     klu_solve of the same matrix, and the solve specialised to the fixed pattern (the one the
//     step uses, nmg/sparse/fixed_pattern_lu.hpp) as a ratio to klu_solve, in the thread's CPU
//     time (robust to the shared machine's load);
//  2. the step that applies or clears a short against an ordinary step;
//  3. wall time of `seconds` simulated (default 10) with the averaged bridge at 20 us and the
//     switching bridge at 5 us, and the real-time factor = simulated / wall seconds (> 1:
//     faster than real time; the same meaning as summary.json's real_time_factor).
// Usage: nmg_emt_plant_bench [seconds]
//        nmg_emt_plant_bench --profile averaged|switching [periods]: only 0.2 s of black start,
//        then `periods` control periods (default 100) in profiled_periods(), for
//        valgrind --tool=callgrind --toggle-collect='*profiled_*' (docs/emt.md); then as many
//        bare klu_solve and fixed-pattern solves of the same matrix (profiled_*_solves).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string_view>
#include <vector>

#include "nmg/emt_plant/emt_plant_model.hpp"
#include "nmg/scenario/layout_loader.h"
#include "cpu_time.h"
#include "klu_bench_cases.h"

namespace nmg::emt_plant::bench {
namespace {

using Clock = std::chrono::steady_clock;
constexpr std::int64_t kControlPeriod_ns = 11'100'000;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

EmtPlantConfig config(inverter::BridgeModel bridge, std::int64_t step_ns) {
  EmtPlantConfig c;
  c.feeder_master_file = std::filesystem::path(NMG_SOURCE_DIR) / "configs/ieee123/IEEE123Master.dss";
  c.use_layout(load_nmg_layout(std::string(NMG_SOURCE_DIR) + "/configs/ieee123/nmg7_layout.yaml"));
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

struct Elapsed {
  double wall_s, cpu_s;
};

// Whole control periods covering `seconds`; returns the wall and CPU time of the stepping alone.
Elapsed run_periods(EmtPlantModel& plant, double seconds) {
  const auto periods = static_cast<std::int64_t>(std::ceil(seconds * 1e9 / kControlPeriod_ns));
  const Clock::time_point t0 = Clock::now();
  const double cpu0 = nmg::bench::thread_cpu_s();
  for (std::int64_t k = 0; k < periods; ++k) plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns);
  return {seconds_since(t0), nmg::bench::thread_cpu_s() - cpu0};
}

void real_time_case(const char* name, inverter::BridgeModel bridge, std::int64_t step_ns, double seconds) {
  const Clock::time_point t0 = Clock::now();
  EmtPlantModel plant(config(bridge, step_ns));
  const double build_s = seconds_since(t0);
  fixed_references(plant);
  const Elapsed t = run_periods(plant, seconds);
  const double simulated_s = static_cast<double>(plant.time_ns()) * 1e-9;
  // CPU time too: on the shared machine the wall time includes waiting for a core.
  std::printf("%-10s h = %2lld us: %.3f s simulated in %.3f s wall, %.3f s CPU (build %.3f s): "
              "real-time factor (simulated / wall) %.3f, %.2f us/step\n",
              name, static_cast<long long>(step_ns / 1000), simulated_s, t.wall_s, t.cpu_s, build_s,
              simulated_s / t.wall_s, t.wall_s / static_cast<double>(plant.simulation().step_index()) * 1e6);
}

// Medians over 7 rounds of the thread's CPU time (being descheduled by the other jobs of the
// shared machine does not count); the rounds alternate between the three cases, so a burst of
// load hits all of them alike.
void step_ratio_case(const char* name, inverter::BridgeModel bridge, std::int64_t step_ns) {
  EmtPlantModel plant(config(bridge, step_ns));
  fixed_references(plant);
  run_periods(plant, 0.2);  // past the black start
  const std::int64_t steps_per_period = kControlPeriod_ns / step_ns;
  // The same matrix alone, with its own factors; the rhs copy is in the time, as in bench/feeder.
  nmg::bench::BareKlu klu(plant.simulation(), 1e-14);
  const int solves = static_cast<int>(20 * steps_per_period);
  double sink = 0.0;
  std::vector<double> step_us, klu_us, fixed_us;
  for (int round = 0; round < 7; ++round) {
    step_us.push_back(nmg::bench::cpu_microseconds_per_call(
                          [&] { plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns); }, 20) /
                      static_cast<double>(steps_per_period));
    klu_us.push_back(nmg::bench::cpu_microseconds_per_call([&] { sink += klu.solve()[0]; }, solves));
    fixed_us.push_back(nmg::bench::cpu_microseconds_per_call([&] { sink += klu.solve_fixed_pattern()[0]; }, solves));
  }
  const double step = nmg::bench::median_of(step_us), bare = nmg::bench::median_of(klu_us);
  const double fixed = nmg::bench::median_of(fixed_us);
  std::printf("7 inverters, %s %lld us (%d unknowns, %zu nonzeros, %zu factor entries; CPU time, median of 7 rounds): EMT step %.2f us, bare "
              "klu_solve %.2f us, fixed-pattern solve %.2f us: EMT step / klu_solve %.2f, fixed-pattern solve / "
              "klu_solve %.2f%s\n",
              name, static_cast<long long>(step_ns / 1000), plant.simulation().stats().unknowns,
              plant.simulation().stats().nonzeros, plant.simulation().stats().factor_nonzeros, step, bare, fixed,
              step / bare, fixed / bare, sink == 12345.678 ? " " : "");
}

// What callgrind measures (--toggle-collect='*profiled_periods*'): whole control periods.
[[gnu::noinline]] void profiled_periods(EmtPlantModel& plant, int periods) {
  for (int k = 0; k < periods; ++k) plant.advance(plant.time_ns(), plant.time_ns() + kControlPeriod_ns);
}

// The same matrix's bare solves, for callgrind (--toggle-collect='*profiled_*_solves*').
[[gnu::noinline]] double profiled_klu_solves(nmg::bench::BareKlu& klu, int solves) {
  double sink = 0.0;
  for (int k = 0; k < solves; ++k) sink += klu.solve()[0];
  return sink;
}

[[gnu::noinline]] double profiled_fixed_pattern_solves(nmg::bench::BareKlu& klu, int solves) {
  double sink = 0.0;
  for (int k = 0; k < solves; ++k) sink += klu.solve_fixed_pattern()[0];
  return sink;
}

int profile_case(const char* which, int periods) {
  const bool switching = std::string_view(which) == "switching";
  if (!switching && std::string_view(which) != "averaged") {
    std::fprintf(stderr, "nmg_emt_plant_bench: --profile takes averaged or switching, not '%s'\n", which);
    return 2;
  }
  const std::int64_t step_ns = switching ? 5'000 : 20'000;
  EmtPlantModel plant(config(switching ? inverter::BridgeModel::switching : inverter::BridgeModel::averaged, step_ns));
  fixed_references(plant);
  run_periods(plant, 0.2);
  const std::int64_t before = plant.simulation().step_index();
  profiled_periods(plant, periods);
  const std::int64_t steps = plant.simulation().step_index() - before;
  nmg::bench::BareKlu klu(plant.simulation(), 1e-14);
  const double sink = profiled_klu_solves(klu, static_cast<int>(steps)) + profiled_fixed_pattern_solves(klu, static_cast<int>(steps));
  std::printf("profiled %lld steps (%s, %lld us), then as many bare klu_solve and fixed-pattern solves%s\n",
              static_cast<long long>(steps), which, static_cast<long long>(step_ns / 1000), sink == 12345.678 ? " " : "");
  return 0;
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
  const double e = nmg::bench::median_of(event_us), n = nmg::bench::median_of(normal_us);
  std::printf("short applied or cleared (%zu events): step %.2f us, ordinary step %.2f us: ratio %.2f\n",
              event_us.size(), e, n, e / n);
}

}  // namespace
}  // namespace nmg::emt_plant::bench

int main(int argc, char** argv) {
  using namespace nmg::emt_plant::bench;
  if (argc > 2 && std::string_view(argv[1]) == "--profile") return profile_case(argv[2], argc > 3 ? std::atoi(argv[3]) : 100);
  const double seconds = argc > 1 ? std::atof(argv[1]) : 10.0;
  step_ratio_case("averaged", nmg::inverter::BridgeModel::averaged, 20'000);
  step_ratio_case("switching", nmg::inverter::BridgeModel::switching, 5'000);
  fault_event_case();
  real_time_case("averaged", nmg::inverter::BridgeModel::averaged, 20'000, seconds);
  real_time_case("switching", nmg::inverter::BridgeModel::switching, 5'000, seconds);
  return 0;
}
