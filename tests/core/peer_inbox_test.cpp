#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "nmg/core/peer_inbox.h"

namespace nmg {
namespace {

const ControlClock kClock{11'100'000};
const ProcessId kSender{Role::Agent, 1}, kMe{Role::Agent, 2};

TEST(PeerInbox, NotCompleteUntilTheSampleDueNowHasArrived) {
  const LinkModel link(1, kClock, LinkParams{});
  PeerInbox<int> box(kSender, kMe, Stream::Sync, PeriodicSchedule(kClock, kClock.period_ns), link);
  EXPECT_TRUE(box.complete_for(0));   // nothing can be due at tick 0
  EXPECT_FALSE(box.complete_for(1));  // the sample of tick 0 is due at tick 1
  box.receive(0, 10);
  EXPECT_TRUE(box.complete_for(1));
  box.release(1);
  ASSERT_TRUE(box.latest());
  EXPECT_EQ(box.latest()->value, 10);
}

TEST(PeerInbox, ASampleIsNotUsableBeforeItsDueTickEvenIfItArrivedEarly) {
  const LinkModel link(1, kClock, LinkParams{3 * kClock.period_ns, 0, 0.0, {}, {}});
  PeerInbox<int> box(kSender, kMe, Stream::Consensus, PeriodicSchedule(kClock, kClock.period_ns), link);
  box.receive(0, 7);
  box.release(2);
  EXPECT_FALSE(box.latest());
  box.release(3);
  ASSERT_TRUE(box.latest());
  EXPECT_EQ(box.latest()->send_tick, 0);
}

// The sender redid tick 4 (the plant reopened it at version 1): its second
// sample replaces the first, and tick 6 (latency 2 ticks) waits for it even
// though a sample of tick 4 is in.
TEST(PeerInbox, AReopenedTicksSampleCountsOnlyInItsFinalVersion) {
  const LinkModel link(1, kClock, LinkParams{2 * kClock.period_ns, 0, 0.0, {}, {}});
  PeerInbox<int> box(kSender, kMe, Stream::Sync, PeriodicSchedule(kClock, kClock.period_ns), link);
  for (Tick s = 0; s < 4; ++s) box.receive(s, 0);
  box.receive(4, 40, 0);
  TickVersions versions;
  versions.saw(4, 1);
  EXPECT_TRUE(box.complete_for(6));  // without the versions: the old sample looks final
  EXPECT_FALSE(box.complete_for(6, versions));
  box.receive(4, 41, 1);
  box.receive(4, 40, 0);  // a stale copy never rolls it back
  EXPECT_TRUE(box.complete_for(6, versions));
  box.release(6);
  ASSERT_TRUE(box.latest());
  EXPECT_EQ(box.latest()->send_tick, 4);
  EXPECT_EQ(box.latest()->value, 41);
}

TEST(PeerInbox, LostSamplesAreNeverWaitedFor) {
  const LinkModel link(1, kClock, LinkParams{0, 0, 1.0, {}, {}});
  PeerInbox<int> box(kSender, kMe, Stream::Sync, PeriodicSchedule(kClock, kClock.period_ns), link);
  EXPECT_TRUE(box.complete_for(50));
  box.receive(10, 1);
  box.release(50);
  EXPECT_FALSE(box.latest());
}

// What is used at each tick depends only on the link model, never on when
// samples physically arrive: feed the same samples in two different arrival
// patterns and compare what is released tick by tick.
TEST(PeerInbox, PhysicalArrivalTimingNeverChangesWhatIsUsed) {
  const LinkModel link(3, kClock, LinkParams{5 * kNsPerMilli, 40 * kNsPerMilli, 0.3, {}, {}});
  const PeriodicSchedule sched(kClock, 2 * kClock.period_ns);
  auto run = [&](unsigned arrival_seed) {
    PeerInbox<int> box(kSender, kMe, Stream::Consensus, sched, link);
    std::mt19937 rng(arrival_seed);
    std::vector<int> used;
    Tick next_to_send = 0;
    for (Tick k = 0; k < 400; ++k) {
      // Deliver a random number of the samples already sent, in order; then
      // wait for completeness as the nodes do before handling tick k.
      const Tick sent_up_to = k - 1;
      while (next_to_send <= sent_up_to && (rng() % 3 != 0 || !box.complete_for(k))) {
        if (sched.fires_at(next_to_send)) box.receive(next_to_send, static_cast<int>(next_to_send) * 10);
        ++next_to_send;
      }
      EXPECT_TRUE(box.complete_for(k));
      box.release(k);
      used.push_back(box.latest() ? box.latest()->value : -1);
    }
    return used;
  };
  const auto a = run(1), b = run(2), c = run(3);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a, c);
  // And the test is not vacuous: samples were lost and used with delay.
  EXPECT_NE(std::count(a.begin(), a.end(), -1), static_cast<long>(a.size()));
}

}  // namespace
}  // namespace nmg
