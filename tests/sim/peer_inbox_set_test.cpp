// A sender that leaves and comes back, and a receiver that comes back: the
// inboxes wait for nothing sent while out, use nothing sent before, and keep
// what was sent after however early it arrived.
#include <gtest/gtest.h>

#include "nmg/sim/peer_inbox_set.h"

namespace nmg::sim {
namespace {

const ControlClock kClock{10'000'000};
const ProcessId kSender{Role::Agent, 1}, kMe{Role::Agent, 2};
constexpr IdMask kBoth = id_bit(1) | id_bit(2);
constexpr IdMask kOnlyMe = id_bit(2);

struct Inbox {
  LinkModel link{1, kClock, LinkParams{}};  // zero latency: due the tick after sending
  PeerInboxSet<int> set;
  std::vector<NeighbourView<int>> views;
  Inbox() { set.add(PeerInbox<int>(kSender, kMe, Stream::Sync, PeriodicSchedule(kClock, kClock.period_ns), link)); }
  // Handles ticks from..to-1 with the sender sending tick k's sample (value k) in time.
  void run(Tick from, Tick to, IdMask live) {
    for (Tick k = from; k < to; ++k) {
      ASSERT_TRUE(set.complete_for(k, live)) << k;
      set.release(k, live, views);
      if (mask_has(live, 1)) set.receive(1, k, static_cast<int>(k));
    }
  }
};

TEST(PeerInboxSetRejoin, ASenderBackFromAPauseIsNotWaitedForWhatItNeverSent) {
  Inbox in;
  in.run(0, 10, kBoth);
  in.run(10, 20, kOnlyMe);  // the sender is out: ticks 10..19 never come
  EXPECT_TRUE(in.set.complete_for(20, kBoth));  // back at 20: nothing of 10..19 is owed
  in.set.release(20, kBoth, in.views);
  EXPECT_FALSE(in.views[0].latest);  // nothing from before the pause is used
  EXPECT_FALSE(in.set.complete_for(21, kBoth));  // what it sends from 20 on is owed
  in.set.receive(1, 20, 20);
  EXPECT_TRUE(in.set.complete_for(21, kBoth));
  in.set.release(21, kBoth, in.views);
  ASSERT_TRUE(in.views[0].latest);
  EXPECT_EQ(in.views[0].latest->value, 20);
}

// A stall is blamed on the sender whose sample is missing (stall_blame.h): the set names it.
TEST(PeerInboxSetMissing, NamesTheLiveSenderWhoseDueSampleIsNotInAndNoOneElse) {
  Inbox in;
  in.run(0, 10, kBoth);  // the sample of tick 9 is in: complete for 10
  EXPECT_EQ(in.set.missing_senders(10, kBoth), 0u);
  in.set.release(10, kBoth, in.views);
  // Tick 10's sample never comes (lost below the link model): owed at 11.
  EXPECT_EQ(in.set.missing_senders(11, kBoth), id_bit(1));
  EXPECT_FALSE(in.set.complete_for(11, kBoth));
  // Out of the run, it is owed nothing.
  EXPECT_EQ(in.set.missing_senders(11, kOnlyMe), 0u);
}

TEST(PeerInboxSetRejoin, AReceiverBackFromAPauseForgetsTheBacklogButKeepsWhatWasSentAfter) {
  Inbox in;
  in.run(0, 10, kBoth);
  // The receiver was stopped for ticks 10..14; its reader then delivers the
  // backlog of 10..14 and tick 15's sample, sent before it handles 15.
  for (Tick k = 10; k <= 15; ++k) in.set.receive(1, k, static_cast<int>(k));
  EXPECT_TRUE(in.set.complete_for(15, kBoth));
  in.set.release(15, kBoth, in.views);
  EXPECT_FALSE(in.views[0].latest);  // 14 was sent before it came back: not used
  EXPECT_TRUE(in.set.complete_for(16, kBoth));  // 15 arrived early and is kept
  in.set.release(16, kBoth, in.views);
  ASSERT_TRUE(in.views[0].latest);
  EXPECT_EQ(in.views[0].latest->value, 15);
}

TEST(PeerInboxSetRejoin, AReceiverStartedMidRunWaitsOnlyForWhatIsSentFromItsFirstTick) {
  Inbox in;  // a restarted process: its first tick is 300
  EXPECT_TRUE(in.set.complete_for(300, kBoth));
  in.set.release(300, kBoth, in.views);
  EXPECT_FALSE(in.set.complete_for(301, kBoth));
  in.set.receive(1, 300, 300);
  EXPECT_TRUE(in.set.complete_for(301, kBoth));
}

}  // namespace
}  // namespace nmg::sim
