#include "nmg/core/coalescing_runner.h"

#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace nmg {
namespace {

TEST(CoalescingRunner, StepsNeverOverlapAndEveryPokeIsSeenByALaterStep) {
  std::atomic<int> inside{0};
  std::atomic<int> overlaps{0};
  std::atomic<long> announced{0};
  long seen = 0;  // written only inside the step: the runner must serialize it
  long steps = 0;
  CoalescingRunner runner([&] {
    if (inside.fetch_add(1) != 0) overlaps.fetch_add(1);
    seen = announced.load();
    ++steps;
    inside.fetch_sub(1);
  });
  constexpr int kThreads = 4;
  constexpr int kPokes = 20000;
  std::vector<std::thread> pokers;
  for (int t = 0; t < kThreads; ++t) {
    pokers.emplace_back([&] {
      for (int i = 0; i < kPokes; ++i) {
        announced.fetch_add(1);  // what a DDS sample arrival announces
        runner.poke();
      }
    });
  }
  for (auto& p : pokers) p.join();
  EXPECT_EQ(overlaps.load(), 0);
  EXPECT_EQ(seen, static_cast<long>(kThreads) * kPokes);  // the last poke was followed by a step
  EXPECT_GE(steps, 1);
  EXPECT_LE(steps, static_cast<long>(kThreads) * kPokes);
}

TEST(CoalescingRunner, APokeWhileTheOwnerHoldsTheLockReturnsAndIsLeftToTheOwner) {
  int steps = 0;
  CoalescingRunner runner([&] { ++steps; });
  {
    std::lock_guard<std::mutex> owner(runner.mutex());
    std::thread poker([&] { runner.poke(); });
    poker.join();  // returned without waiting for the lock
    EXPECT_EQ(steps, 0);
  }
  runner.poke();
  EXPECT_EQ(steps, 1);
}

}  // namespace
}  // namespace nmg
