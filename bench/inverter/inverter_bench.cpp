// Cost per EMT step of one grid-forming inverter (averaged and switching) attached to a
// small circuit (inverter + LCL + delta / grounded-wye transformer + a 4.16 kV RL
// load), as a ratio to the bare step of the same circuit (sim.step() alone, the bridge
// volt-seconds held). Prints the ratios at the end.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "nmg/emt/impedance_load.hpp"
#include "nmg/inverter/inverter_with_transformer.hpp"
#include "bench_times.h"

namespace {

using namespace nmg;
using namespace nmg::inverter;

struct Rig {
  std::unique_ptr<GridFormingInverter> inv;
  std::unique_ptr<emt::Simulation> sim;
};

Rig make_rig(double step_s, BridgeModel model) {
  Rig r;
  InverterParams p;
  r.inv = std::make_unique<GridFormingInverter>(p, step_s);
  r.inv->set_model(model);
  emt::Circuit c;
  const emt::Nodes<3> hv = c.add_three_phase_bus("hv");
  add_inverter_with_transformer(c, *r.inv, "ibr", hv);
  const auto z = emt::PhaseImpedance::from_power(0.6e6 / 3.0, 0.3e6 / 3.0, 4160.0 / std::sqrt(3.0), 60.0);
  c.add<emt::ImpedanceLoad<3>>("load", emt::wye_terminals<3>(hv, emt::kGround), std::array{z, z, z});
  r.sim = std::make_unique<emt::Simulation>(std::move(c), emt::SimulationOptions{step_s});
  r.inv->set_references(p.rating.omega_rad_s(), p.rating.v_peak_v(), 0.0);
  // Reach the operating point first (0.1 s) so that the loops and PWM are active.
  for (int n = 0; n < static_cast<int>(0.1 / step_s); ++n) {
    r.inv->before_step(r.sim->time_s());
    r.sim->step();
    r.inv->after_step(*r.sim);
  }
  return r;
}

void BM_BareCircuitStep(benchmark::State& state) {
  const double step = state.range(0) * 1e-6;
  Rig r = make_rig(step, BridgeModel::averaged);
  for (auto _ : state) r.sim->step();
  state.counters["step_us"] = step * 1e6;
}

void BM_InverterStep(benchmark::State& state) {
  const double step = state.range(0) * 1e-6;
  const auto model = state.range(1) == 0 ? BridgeModel::averaged : BridgeModel::switching;
  Rig r = make_rig(step, model);
  for (auto _ : state) {
    r.inv->before_step(r.sim->time_s());
    r.sim->step();
    r.inv->after_step(*r.sim);
  }
  state.counters["step_us"] = step * 1e6;
}

BENCHMARK(BM_BareCircuitStep)->Arg(20)->Arg(5);
BENCHMARK(BM_InverterStep)->Args({20, 0})->Args({5, 0})->Args({5, 1})->Args({20, 1});

// The ratios, from the times of one run.
void print_ratios(const nmg::bench::BenchTimes& times) {
  auto t = [&](const std::string& k) { return times.time(k); };
  const double bare20 = t("BM_BareCircuitStep/20"), bare5 = t("BM_BareCircuitStep/5");
  std::printf("\nper EMT step (ns): bare circuit %.0f (20 us), %.0f (5 us)\n", bare20, bare5);
  std::printf("averaged  at 20 us: %.0f ns, ratio to bare step %.2f\n", t("BM_InverterStep/20/0"), t("BM_InverterStep/20/0") / bare20);
  std::printf("averaged  at  5 us: %.0f ns, ratio to bare step %.2f\n", t("BM_InverterStep/5/0"), t("BM_InverterStep/5/0") / bare5);
  std::printf("switching at  5 us: %.0f ns, ratio to bare step %.2f; 1 s simulated = %.0f ms of stepping\n",
              t("BM_InverterStep/5/1"), t("BM_InverterStep/5/1") / bare5, t("BM_InverterStep/5/1") * 2e5 * 1e-6);
  std::printf("switching at 20 us: %.0f ns, ratio to bare step %.2f\n", t("BM_InverterStep/20/1"), t("BM_InverterStep/20/1") / bare20);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  nmg::bench::BenchTimes times;
  benchmark::RunSpecifiedBenchmarks(&times);
  print_ratios(times);
  benchmark::Shutdown();
  return 0;
}
