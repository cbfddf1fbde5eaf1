// The time loop never allocates: stepping, breaker events (restamp + klu_refactor, and
// the critically damped step across each) and tap changes are counted through a replaced global operator new and SuiteSparse's
// malloc hooks. Its own executable, because the replacement is global.
#include <gtest/gtest.h>

#include <SuiteSparse_config.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "emt_test_support.hpp"
#include "nmg/emt/breaker.hpp"
#include "nmg/emt/controlled_source.hpp"
#include "nmg/emt/impedance_load.hpp"
#include "nmg/emt/line_section.hpp"
#include "nmg/emt/transformer.hpp"
#include "overhead_line_data.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void note_allocation() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void* counting_malloc(std::size_t n) {
  note_allocation();
  return std::malloc(n);
}
void* counting_calloc(std::size_t n, std::size_t size) {
  note_allocation();
  return std::calloc(n, size);
}
void* counting_realloc(void* p, std::size_t n) {
  note_allocation();
  return std::realloc(p, n);
}
// Out of line so that GCC does not pair the free() with a visible new expression.
[[gnu::noinline]] void release(void* p) noexcept { std::free(p); }
}  // namespace

void* operator new(std::size_t n) {
  note_allocation();
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { release(p); }
void operator delete[](void* p) noexcept { release(p); }
void operator delete(void* p, std::size_t) noexcept { release(p); }
void operator delete[](void* p, std::size_t) noexcept { release(p); }

namespace nmg::emt::test {
namespace {

TEST(NoAllocation, StepsCriticallyDampedBreakerEventsAndTapChangesDoNotAllocate) {
  SuiteSparse_config.malloc_func = counting_malloc;
  SuiteSparse_config.calloc_func = counting_calloc;
  SuiteSparse_config.realloc_func = counting_realloc;

  Circuit c;
  const Nodes<3> s = c.add_three_phase_bus("s"), m = c.add_three_phase_bus("m"), n = c.add_three_phase_bus("n"),
                 lv = c.add_three_phase_bus("lv");
  c.add<SinusoidalVoltageSource<3>>("source", s, ground_nodes<3>(), balanced_phasors(4160.0, 0.0), kF60);
  c.add<LineSection<3>>("line", s, m, LineParameters<3>::per_length(config1_r_ohm_per_mile(), config1_x_ohm_per_mile(),
                                                                     config1_c_f_per_mile(), 1.0, kF60));
  auto& brk = c.add<Breaker<3>>("brk", m, n, true);
  const auto z = PhaseImpedance::from_power(100e3, 50e3, 2400.0, kF60);
  c.add<ImpedanceLoad<3>>("load", wye_terminals<3>(n, kGround), std::array{z, z, z});
  TransformerParameters<2> tp;
  tp.rated_va = 500e3;
  tp.windings[0] = {WindingConnection::wye, m, kGround, 4160.0, 1.0, 0.01};
  tp.windings[1] = {WindingConnection::delta_ab, lv, kGround, 480.0, 1.0, 0.01};
  tp.x_pu = {0.05};
  tp.x_magnetizing_pu = 500.0;
  auto& xf = c.add<Transformer<2>>("xf", tp);
  c.add<ImpedanceLoad<3>>("lv_load", wye_terminals<3>(lv, kGround), std::array{z, z, z});
  auto& inverter = c.add<ControlledSource<3>>("inverter", SourceKind::current, n, ground_nodes<3>());
  Simulation sim(std::move(c), {20e-6});
  sim.step();

  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 2000; ++k) {
    inverter.set_value(Vec<3>::Constant(0.01 * k));
    if (k % 500 == 100) sim.set_switch(brk, !brk.closed());
    if (k == 1500) xf.set_tap(1, 1.0125);
    sim.step();
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_EQ(sim.stats().refactorizations, 5);  // 4 breaker events and 1 tap change
  // Each breaker event was a critically damped step (two backward-Euler half steps),
  // none needed a fresh factorization (klu_factor allocates its numeric object).
  EXPECT_EQ(sim.stats().critically_damped_steps, 4);
  EXPECT_EQ(sim.stats().fresh_factorizations, 0);

  // The counter works: building a simulation allocates.
  g_counting = true;
  { Circuit other; other.add_node("x"); }
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
}

}  // namespace
}  // namespace nmg::emt::test
