// The copy a follower keeps to redo a reopened tick (AgentCore::save, every
// tick) reuses its storage: once warmed up it allocates nothing. Its own
// executable: it replaces the global operator new to count.
#include <gtest/gtest.h>

#include <cstdlib>
#include <new>

#include "one_mg_agent.h"

namespace {
std::size_t g_allocations = 0;
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace nmg::sim {
namespace {

TEST(AgentCoreSave, OnceWarmedUpSavingTheStateAllocatesNothing) {
  Agent1 a;
  constexpr IdMask kAll = 0b111;
  std::size_t during_save = 0, first_save = 0;
  for (Tick t = 0; t < 200; ++t) {
    ASSERT_TRUE(a.core.ready(clock_at(t, kAll)));
    const std::size_t before = g_allocations;
    a.core.save();
    if (t == 0) first_save = g_allocations - before;
    if (t >= 20) during_save += g_allocations - before;
    a.core.handle(clock_at(t, kAll), measurement_at(t));
    a.receive_tick(t, kAll);
    a.core.settle();
  }
  EXPECT_GT(first_save, 0u);  // the copies are made then: the count works
  EXPECT_EQ(during_save, 0u);
}

}  // namespace
}  // namespace nmg::sim
